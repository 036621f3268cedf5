//! Added mass (`docs/physics.md` section 2).
//!
//! Every shape's added mass is returned as the diagonal of `M11` (translation, kg) and `M22`
//! (rotation, kg m^2) in the body frame; the force-moment coupling `M12` vanishes for the shapes
//! treated here, which are symmetric fore and aft, and is carried for the strips of a tapered link
//! (`reactive::lateral_strip_added_mass`).

use crate::shape::Shape;
use crate::wrench::Wrench;
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// The added-mass matrix of a body in its own frame, about its centre of mass: the 6x6
/// `[[M11, M12], [M12^T, M22]]` with diagonal `M11` and `M22`, so that the fluid's impulse is
/// `P = M11 v + M12 omega` and its angular impulse `L = M12^T v + M22 omega` (Kirchhoff; Lamb,
/// *Hydrodynamics*, art. 124).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AddedMassMatrices {
    /// Diagonal of `M11`, kg: added mass for translation along body x, y, z.
    pub translational: DVec3,
    /// Diagonal of `M22`, kg m^2: added inertia for rotation about body x, y, z.
    pub rotational: DVec3,
    /// `M12`, kg m: the impulse that a rotation makes (row: impulse axis, column: rotation axis).
    /// Zero for a body symmetric fore and aft about its centre.
    pub coupling: DMat3,
}

impl Default for AddedMassMatrices {
    /// No added mass (not glam's default `M12`, the identity).
    fn default() -> Self {
        Self::ZERO
    }
}

impl AddedMassMatrices {
    /// No added mass.
    pub const ZERO: Self = Self::diagonal(DVec3::ZERO, DVec3::ZERO);

    /// Diagonal `M11` and `M22`, no coupling.
    #[must_use]
    pub const fn diagonal(translational: DVec3, rotational: DVec3) -> Self {
        Self { translational, rotational, coupling: DMat3::ZERO }
    }

    /// The fluid's impulse and angular impulse for a body velocity (body frame):
    /// `P = M11 v + M12 omega`, `L = M12^T v + M22 omega`.
    #[must_use]
    pub fn impulse(&self, v: DVec3, omega: DVec3) -> (DVec3, DVec3) {
        (self.translational * v + self.coupling * omega, self.coupling.transpose() * v + self.rotational * omega)
    }

    /// The isotropic part `m_iso`: the smallest diagonal entry of `M11`, which rapier can carry
    /// exactly in a link's scalar mass.
    #[must_use]
    pub fn isotropic_mass(&self) -> f64 {
        self.translational.min_element()
    }

    /// The anisotropic rest `M11 - m_iso I`, kg.
    #[must_use]
    pub fn anisotropic_rest(&self) -> DVec3 {
        self.translational - DVec3::splat(self.isotropic_mass())
    }

    /// The sum of two added masses (of parts of one body, about the same point and axes).
    #[must_use]
    pub fn plus(&self, other: &Self) -> Self {
        Self {
            translational: self.translational + other.translational,
            rotational: self.rotational + other.rotational,
            coupling: self.coupling + other.coupling,
        }
    }

    /// `other - self`: what turns this added mass into `other`.
    #[must_use]
    pub fn change_to(&self, other: &Self) -> Self {
        Self {
            translational: other.translational - self.translational,
            rotational: other.rotational - self.rotational,
            coupling: other.coupling - self.coupling,
        }
    }

    /// Every matrix times `f`.
    #[must_use]
    pub fn scaled(&self, f: f64) -> Self {
        Self { translational: f * self.translational, rotational: f * self.rotational, coupling: f * self.coupling }
    }

    /// `self + f (other - self)`: the blend at `f` in [0, 1] (a fin deploying, `f` its factor).
    #[must_use]
    pub fn blend(&self, other: &Self, f: f64) -> Self {
        self.plus(&self.change_to(other).scaled(f))
    }

    /// What a rigid body's scalar mass and principal inertia cannot carry: the anisotropic rest,
    /// no `M22`, and the coupling `M12` (`docs/physics.md` section 2.8).
    #[must_use]
    pub fn rest(&self) -> Self {
        Self { translational: self.anisotropic_rest(), rotational: DVec3::ZERO, coupling: self.coupling }
    }
}

/// Sphere of radius `r`: `m_a = 1/2 rho V = 2/3 pi rho r^3` on every axis, no rotational added
/// mass (Lamb, *Hydrodynamics*, art. 92).
#[must_use]
pub fn sphere(density: f64, radius: f64) -> AddedMassMatrices {
    AddedMassMatrices::diagonal(DVec3::splat(2.0 / 3.0 * PI * density * radius.powi(3)), DVec3::ZERO)
}

/// Lamb's k-factors of a prolate spheroid (Lamb, *Hydrodynamics*, art. 373; Newman, *Marine
/// Hydrodynamics*, 4.13): with `e = sqrt(1 - b^2/a^2)`, `L = ln((1+e)/(1-e))`,
/// `alpha0 = 2(1-e^2)/e^3 (L/2 - e)`, `beta0 = 1/e^2 - (1-e^2)/(2 e^3) L`,
/// `k1 = alpha0/(2 - alpha0)`, `k2 = beta0/(2 - beta0)`,
/// `k' = e^4 (beta0 - alpha0) / ((2 - e^2)(2 e^2 - (2 - e^2)(beta0 - alpha0)))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LambFactors {
    /// Longitudinal factor (translation along the long axis).
    pub k1: f64,
    /// Transverse factor (translation across the long axis).
    pub k2: f64,
    /// Rotational factor (rotation about a transverse axis).
    pub k_prime: f64,
}

impl LambFactors {
    /// The factors of a prolate spheroid with semi-axes `a > b = c`.
    ///
    /// A sphere (`a = b`) is the limit `k1 = k2 = 1/2`, `k' = 0`; below an eccentricity of 1e-4
    /// that limit is returned, since the closed form loses all its digits there.
    #[must_use]
    pub fn prolate_spheroid(a: f64, b: f64) -> Self {
        let e = (1.0 - (b * b) / (a * a)).sqrt();
        if e < 1e-4 {
            return Self { k1: 0.5, k2: 0.5, k_prime: 0.0 };
        }
        let e2 = e * e;
        let e3 = e2 * e;
        let l = ((1.0 + e) / (1.0 - e)).ln();
        let alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * l - e);
        let beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * l;
        let k1 = alpha0 / (2.0 - alpha0);
        let k2 = beta0 / (2.0 - beta0);
        let d = beta0 - alpha0;
        let k_prime = e2 * e2 * d / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * d));
        Self { k1, k2, k_prime }
    }

    /// `M11 = diag(k1, k2, k2) m`, `M22 = diag(0, k', k') I` on a chosen basis: `m` and `I` are
    /// the displaced water's mass and transverse inertia (Lamb), or the robot's own mass and
    /// inertia (as paper 002 does, its eqs. 27-29).
    #[must_use]
    pub fn on_basis(&self, mass: f64, transverse_inertia: f64) -> AddedMassMatrices {
        AddedMassMatrices::diagonal(
            DVec3::new(self.k1, self.k2, self.k2) * mass,
            DVec3::new(0.0, self.k_prime, self.k_prime) * transverse_inertia,
        )
    }
}

/// Prolate spheroid `a > b = c` (long axis x) by Lamb's factors on the displaced water:
/// `m_f = rho 4/3 pi a b^2`, `I_f = m_f (a^2 + b^2)/5`.
#[must_use]
pub fn prolate_spheroid(density: f64, a: f64, b: f64) -> AddedMassMatrices {
    let m_f = density * 4.0 / 3.0 * PI * a * b * b;
    let i_f = m_f * (a * a + b * b) / 5.0;
    LambFactors::prolate_spheroid(a, b).on_basis(m_f, i_f)
}

/// The shape integrals of an ellipsoid with semi-axes `r = (r_x, r_y, r_z)`:
/// `kappa_i = r_x r_y r_z * integral_0^inf ds / ((r_i^2 + s) sqrt((r_x^2+s)(r_y^2+s)(r_z^2+s)))`
/// (Lamb art. 114, his alpha0, beta0, gamma0; they sum to 2), by quadrature in `u = ln s`, where
/// the integrand is smooth whatever the axis ratios (its features sit at `s ~ r_i^2`):
/// composite 8-point Gauss-Legendre on panels of width 1/4 from `s_lo = 1e-10 r_min^2` to
/// `s_hi = 1e8 r_max^2`, plus both tails in closed form (below `s_lo` the integrand is its value
/// at 0; above `s_hi` it is `s^(-5/2)`, to first order). Relative error below 1e-12 for axis
/// ratios up to 1000 (checked by `kappas_sum_to_two`). Semi-axes whose squares leave f64's range
/// (below about 1e-154 or above 1e154) give NaN, never a loop without end: the engine refuses such
/// shapes before it asks (`docs/physics.md` 2.4).
#[must_use]
pub fn ellipsoid_kappa(r: DVec3) -> DVec3 {
    let r2 = r * r;
    let product = r.x * r.y * r.z;
    let integrand = |s: f64| -> DVec3 {
        let d = r2 + DVec3::splat(s);
        let root = (d.x * d.y * d.z).sqrt();
        DVec3::ONE / (d * root)
    };
    let (s_lo, s_hi) = (1e-10 * r2.min_element(), 1e8 * r2.max_element());
    if !(s_lo > 0.0 && s_hi.is_finite()) {
        return DVec3::NAN;
    }
    let (u_lo, u_hi) = (s_lo.ln(), s_hi.ln());
    // At most ln(1e18 (r_max/r_min)^2) * 4 panels: about 4000 for the f64 extremes.
    let panels = ((u_hi - u_lo) * 4.0).ceil() as usize;
    let body = gauss_legendre(|u| integrand(u.exp()) * u.exp(), u_lo, u_hi, panels);
    let below = integrand(0.0) * s_lo;
    let above = DVec3::splat(2.0 / 3.0 * s_hi.powf(-1.5));
    product * (body + below + above)
}

/// Composite 8-point Gauss-Legendre quadrature of a vector function over `[a, b]`.
fn gauss_legendre(f: impl Fn(f64) -> DVec3, a: f64, b: f64, panels: usize) -> DVec3 {
    const NODES: [f64; 4] =
        [0.183_434_642_495_649_8, 0.525_532_409_916_329, 0.796_666_477_413_626_7, 0.960_289_856_497_536_3];
    const WEIGHTS: [f64; 4] =
        [0.362_683_783_378_362, 0.313_706_645_877_887_3, 0.222_381_034_453_374_5, 0.101_228_536_290_376_3];
    let h = (b - a) / panels as f64;
    let mut sum = DVec3::ZERO;
    for p in 0..panels {
        let mid = a + (p as f64 + 0.5) * h;
        for (x, w) in NODES.iter().zip(WEIGHTS) {
            sum += w * (f(mid - 0.5 * h * x) + f(mid + 0.5 * h * x));
        }
    }
    sum * 0.5 * h
}

/// General ellipsoid with semi-axes `r` (Lamb art. 114 and 121; Korotkin, *Added Masses of Ship
/// Structures*, 2009, 2.1): with `V = 4/3 pi r_x r_y r_z` and the `kappa` of [`ellipsoid_kappa`],
/// `m_A,i = rho V kappa_i / (2 - kappa_i)`,
/// `I_A,i = rho V / 5 (r_j^2 - r_k^2)^2 (kappa_k - kappa_j) / (2 (r_j^2 - r_k^2) + (r_j^2 + r_k^2)(kappa_j - kappa_k))`.
/// The rotational formula is 0/0 about an axis of symmetry (`r_j = r_k`): the added inertia about
/// it is zero, and that is returned when the two semi-axes agree to 1e-9 relative.
#[must_use]
pub fn ellipsoid(density: f64, r: DVec3) -> AddedMassMatrices {
    let volume = 4.0 / 3.0 * PI * r.x * r.y * r.z;
    let kappa = ellipsoid_kappa(r);
    let translational = density * volume * kappa / (DVec3::splat(2.0) - kappa);
    let rot = |rj: f64, rk: f64, kj: f64, kk: f64| -> f64 {
        let (a, b) = (rj * rj, rk * rk);
        if (a - b).abs() <= 1e-9 * (a + b) {
            return 0.0;
        }
        density * volume / 5.0 * (a - b).powi(2) * (kk - kj) / (2.0 * (a - b) + (a + b) * (kj - kk))
    };
    let rotational =
        DVec3::new(rot(r.y, r.z, kappa.y, kappa.z), rot(r.z, r.x, kappa.z, kappa.x), rot(r.x, r.y, kappa.x, kappa.y));
    AddedMassMatrices::diagonal(translational, rotational)
}

/// Added-mass coefficient `k` of a rectangular flat plate moving normal to itself, against its
/// aspect ratio span/chord (Brennen 1982, "A review of added mass and fluid inertial forces",
/// NCEL CR 82.010, after Patton 1965; the same table is DNV-RP-H103, 2011, Table A-2, whose
/// entries these are): `M_a = k pi rho c^2 b / 4`, `k -> 1` for a long plate (strip theory).
/// Linear interpolation between the table's entries; for an aspect ratio below 1 the plate is
/// turned so that the longer side is the span.
#[must_use]
pub fn rectangular_plate_factor(aspect_ratio: f64) -> f64 {
    const TABLE: [(f64, f64); 13] = [
        (1.0, 0.579),
        (1.25, 0.642),
        (1.5, 0.690),
        (1.59, 0.704),
        (2.0, 0.757),
        (2.5, 0.801),
        (3.0, 0.830),
        (3.17, 0.840),
        (4.0, 0.872),
        (5.0, 0.897),
        (6.25, 0.917),
        (8.0, 0.934),
        (10.0, 0.947),
    ];
    let ar = if aspect_ratio < 1.0 { 1.0 / aspect_ratio } else { aspect_ratio };
    if ar >= 10.0 {
        // Beyond the table: approach 1 as 1 - 0.53/AR, which meets the last entry at AR = 10.
        return 1.0 - 0.53 / ar;
    }
    let i = TABLE.iter().position(|&(a, _)| a > ar).unwrap_or(TABLE.len() - 1).max(1);
    let (a0, k0) = TABLE[i - 1];
    let (a1, k1) = TABLE[i];
    k0 + (k1 - k0) * (ar - a0) / (a1 - a0)
}

/// The factors that scale a rectangular plate's strip-theory added mass for its finite span:
/// `normal` on the normal added mass, `about_long` and `about_short` on the added inertia about the
/// axis along the plate's longer and its shorter side.
///
/// [`PlateFactors::rectangle`] takes `normal` from Patton's table
/// ([`rectangular_plate_factor`]) and the rotational ones as `normal` times the ratios of
/// [`elliptic_plate_rotation_ratios`]: no table of rotational coefficients for rectangular plates
/// is known to us, and the exact elliptic plate of the same aspect ratio shows that a finite span
/// reduces the two rotations differently from the translation (for a circular disk the end loss
/// about the axis along the strips is a third smaller than in translation, across them a third
/// larger; `docs/physics.md` section 2.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateFactors {
    /// On the normal added mass (Patton's `k`).
    pub normal: f64,
    /// On the added inertia about the axis along the longer side.
    pub about_long: f64,
    /// On the added inertia about the axis along the shorter side.
    pub about_short: f64,
}

impl PlateFactors {
    /// Strip theory as it is: every factor 1 (an infinitely long plate).
    pub const STRIP: Self = Self { normal: 1.0, about_long: 1.0, about_short: 1.0 };

    /// A rectangular plate of aspect ratio span/chord: Patton's `k` on the normal added mass and
    /// `k` times the elliptic plate's ratios on the rotations.
    #[must_use]
    pub fn rectangle(aspect_ratio: f64) -> Self {
        Self::with_normal(rectangular_plate_factor(aspect_ratio), aspect_ratio)
    }

    /// A given normal factor `k` (a paper's `k_trans`) with the rotations scaled from it by the
    /// elliptic plate's ratios at this aspect ratio.
    #[must_use]
    pub fn with_normal(k: f64, aspect_ratio: f64) -> Self {
        let (long, short) = elliptic_plate_rotation_ratios(aspect_ratio);
        Self { normal: k, about_long: k * long, about_short: k * short }
    }
}

/// How much less (or more) a finite span reduces a thin elliptic plate's added inertia than its
/// normal added mass, about the axis along its longer side and along its shorter side:
/// `(kappa_long / kappa_n, kappa_short / kappa_n)`, each `kappa` the exact added mass or inertia
/// (Lamb's ellipsoid, [`ellipsoid`], at a thickness of 1e-6 of the shorter semi-axis) over the
/// same plate's strip theory. For semi-axes `a <= b` strip theory gives `4/3 pi rho a^2 b` normal
/// to the plate, `2/15 pi rho a^4 b` about the long axis and `4/15 pi rho a^2 b^3` about the short
/// one. For a circular disk (Lamb: `8/3 rho a^3` and `16/45 rho a^5`) the ratios are exactly 4/3
/// and 2/3; both tend to 1 for a long plate (slender-body theory). An aspect ratio below 1 is
/// turned, as in [`rectangular_plate_factor`].
#[must_use]
pub fn elliptic_plate_rotation_ratios(aspect_ratio: f64) -> (f64, f64) {
    let ar = if aspect_ratio < 1.0 { 1.0 / aspect_ratio } else { aspect_ratio };
    // Semi-axes: 1 along x (short), ar along z (long), thin along the normal y.
    let m = ellipsoid(1.0, DVec3::new(1.0, 1e-6, ar));
    let normal = m.translational.y / (4.0 / 3.0 * PI * ar);
    let about_long = m.rotational.z / (2.0 / 15.0 * PI * ar);
    let about_short = m.rotational.x / (4.0 / 15.0 * PI * ar.powi(3));
    (about_long / normal, about_short / normal)
}

/// How a plate's added mass was obtained, for the link's record: strip theory and its factors.
#[must_use]
pub fn plate_basis(f: &PlateFactors) -> String {
    format!(
        "flat-plate strip theory, k = {:.4} (rotation: {:.4} about the long side, {:.4} about the short)",
        f.normal, f.about_long, f.about_short
    )
}

/// Flat plate by strip theory (chord `c` along x, span `b` along z, normal y), scaled by the
/// finite-span factors `f`. The strips run across the longer side `l = max(c, b)`, each a 2D plate
/// of the shorter side `s = min(c, b)`: normal added mass `M_a = f.normal pi rho s^2 l / 4` (for
/// `c <= b` the familiar `k pi rho c^2 b / 4`); none in the plate's plane. Rotation: about the
/// axis along `l` each strip adds `pi rho s^4 / 128` per unit length (a 2D plate turning about its
/// middle, Newman 4.13), so `f.about_long pi rho s^4 l / 128`; about the axis along `s` the
/// strips' normal added mass at lever up to `l / 2` gives `f.about_short pi rho s^2 l^3 / 48`;
/// none about the normal. [`flat_plate_oriented`] gives the same plate with its normal and span
/// along other body axes.
#[must_use]
pub fn flat_plate(density: f64, chord: f64, span: f64, f: PlateFactors) -> AddedMassMatrices {
    flat_plate_oriented(density, chord, span, f, Axis::Y, Axis::Z).expect("y and z are different axes")
}

/// A body axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Body x.
    X,
    /// Body y.
    Y,
    /// Body z.
    Z,
}

impl Axis {
    fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// [`flat_plate`]'s strip-theory matrices for a plate whose normal lies along the body axis
/// `normal` and whose span along `span` (the chord along the third axis): with `s = min(c, b)`
/// and `l = max(c, b)`, `f.normal pi rho s^2 l / 4` on the normal axis,
/// `f.about_long pi rho s^4 l / 128` about the axis along `l`, `f.about_short pi rho s^2 l^3 / 48`
/// about the axis along `s`, none about the normal (for `c <= b`: `c^2 b / 4` normal, `c^4 b / 128`
/// about the span, `c^2 b^3 / 48` about the chord). `None` when `normal` and `span` are the same
/// axis.
#[must_use]
pub fn flat_plate_oriented(
    density: f64,
    chord: f64,
    span: f64,
    f: PlateFactors,
    normal: Axis,
    span_axis: Axis,
) -> Option<AddedMassMatrices> {
    if normal == span_axis {
        return None;
    }
    let chord_axis = 3 - normal.index() - span_axis.index();
    // The strips run across the longer side: (short, long) and the axes along each.
    let (short, long, short_axis, long_axis) = if chord <= span {
        (chord, span, chord_axis, span_axis.index())
    } else {
        (span, chord, span_axis.index(), chord_axis)
    };
    let mut translational = DVec3::ZERO;
    translational[normal.index()] = f.normal * PI * density * short * short * long / 4.0;
    let mut rotational = DVec3::ZERO;
    rotational[short_axis] = f.about_short * PI * density * short * short * long.powi(3) / 48.0;
    rotational[long_axis] = f.about_long * PI * density * short.powi(4) * long / 128.0;
    Some(AddedMassMatrices::diagonal(translational, rotational))
}

/// Long circular cylinder of radius `r` and length `L` along x, by strip theory: normal added mass
/// `rho pi r^2 L` on y and z, none along the axis; rotation about a transverse axis through the
/// centre `rho pi r^2 L^3 / 12`, none about the axis (Newman 4.13).
#[must_use]
pub fn long_cylinder(density: f64, radius: f64, length: f64) -> AddedMassMatrices {
    let normal = density * PI * radius * radius * length;
    let transverse = normal * length * length / 12.0;
    AddedMassMatrices::diagonal(DVec3::new(0.0, normal, normal), DVec3::new(0.0, transverse, transverse))
}

/// The default added mass of a shape: sphere and ellipsoid exactly, plate and cylinder by strip
/// theory, box and capsule by the enclosing ellipsoid (as MuJoCo does).
#[must_use]
pub fn for_shape(density: f64, shape: &Shape) -> AddedMassMatrices {
    match *shape {
        Shape::Sphere { radius } => sphere(density, radius),
        Shape::Ellipsoid { semi_axes } => ellipsoid(density, semi_axes),
        Shape::Box { .. } | Shape::Capsule { .. } => ellipsoid(density, shape.enclosing_ellipsoid()),
        Shape::Cylinder { radius, length } => long_cylinder(density, radius, length),
        Shape::Plate { chord, span, .. } => flat_plate(density, chord, span, PlateFactors::rectangle(span / chord)),
    }
}

/// The velocity-only Kirchhoff terms of added mass (`docs/physics.md` section 2.1) in the body
/// frame, with `(P, L)` the fluid's impulses ([`AddedMassMatrices::impulse`]): `f = -omega x P`,
/// `g = -v x P - omega x L`. The term `-v x P` is the Munk moment, which turns a slender body
/// broadside. The acceleration terms are in [`kirchhoff_wrench`].
#[must_use]
pub fn kirchhoff_velocity_terms(m: &AddedMassMatrices, v: DVec3, omega: DVec3) -> Wrench {
    let (p, h) = m.impulse(v, omega);
    Wrench::new(-omega.cross(p), -v.cross(p) - omega.cross(h))
}

/// Kirchhoff's whole force and moment of the fluid on a body (`docs/physics.md` section 2.1), body
/// frame, from its velocity `(v, omega)` and the rates of change `(dv, domega)` of those body-frame
/// components: `F = -d/dt P - omega x P`, `T = -d/dt L - omega x L - v x P`, with
/// `d/dt (P, L) = M (dv, domega)`.
#[must_use]
pub fn kirchhoff_wrench(m: &AddedMassMatrices, v: DVec3, omega: DVec3, dv: DVec3, domega: DVec3) -> Wrench {
    let (dp, dh) = m.impulse(dv, domega);
    let mut w = kirchhoff_velocity_terms(m, v, omega);
    w.force -= dp;
    w.torque -= dh;
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn sphere_added_mass_is_half_the_displaced_water() {
        // docs/validation.md A1: r = 0.05 m -> 0.2618 kg.
        let m = sphere(1000.0, 0.05);
        assert!((m.translational.x - 0.2618).abs() < 1e-4);
    }

    #[test]
    fn lamb_factors_match_the_table() {
        // docs/validation.md A4: L/D = 2, 5, 10.
        for (ratio, k1, k2, kp) in
            [(2.0, 0.2100, 0.7042, 0.2394), (5.0, 0.0591, 0.8943, 0.6999), (10.0, 0.0207, 0.9602, 0.8835)]
        {
            let f = LambFactors::prolate_spheroid(ratio, 1.0);
            assert!(
                (f.k1 - k1).abs() < 1e-3 && (f.k2 - k2).abs() < 1e-3 && (f.k_prime - kp).abs() < 1e-3,
                "{ratio}: {f:?}"
            );
        }
    }

    #[test]
    fn ellipsoid_integrals_agree_with_lamb_on_a_spheroid() {
        // docs/validation.md A5: a = 0.25, b = c = 0.05.
        let lamb = prolate_spheroid(1000.0, 0.25, 0.05);
        let general = ellipsoid(1000.0, DVec3::new(0.25, 0.05, 0.05));
        assert!(rel(lamb.translational.x, 0.154_779) < 1e-4 && rel(lamb.translational.y, 2.341_169) < 1e-4);
        assert!(rel(lamb.rotational.y, 0.023_818_7) < 1e-4 && lamb.rotational.x == 0.0);
        for i in 0..3 {
            assert!(rel(general.translational[i], lamb.translational[i]) < 1e-9, "axis {i}");
        }
        assert!(rel(general.rotational.y, lamb.rotational.y) < 1e-9 && general.rotational.x == 0.0);
    }

    #[test]
    fn a_sphere_is_the_ellipsoid_limit() {
        let k = ellipsoid_kappa(DVec3::splat(0.3));
        assert!((k - DVec3::splat(2.0 / 3.0)).abs().max_element() < 1e-12);
        assert_eq!(LambFactors::prolate_spheroid(1.0, 1.0).k1, 0.5);
    }

    #[test]
    fn kappas_sum_to_two() {
        // alpha0 + beta0 + gamma0 = 2 for any ellipsoid (Lamb art. 114).
        for r in [DVec3::new(0.4, 0.1, 0.03), DVec3::new(1.0, 0.5, 0.001), DVec3::new(0.002, 1.0, 0.3)] {
            let k = ellipsoid_kappa(r);
            assert!((k.x + k.y + k.z - 2.0).abs() < 1e-12, "{r:?}: {k:?}");
        }
    }

    #[test]
    fn a_long_plate_approaches_strip_theory() {
        // chord 0.1, span 0.5, k = 1: M_a = pi * 1000 * 0.01 * 0.5 / 4 = 3.92699 kg.
        let m = flat_plate(1000.0, 0.1, 0.5, PlateFactors::STRIP);
        assert!((m.translational.y - 3.926_991).abs() < 1e-6);
        assert_eq!(m.translational.x, 0.0);
        assert_eq!(m.translational.z, 0.0);
        assert_eq!(rectangular_plate_factor(1.0), 0.579);
        assert_eq!(rectangular_plate_factor(0.5), 0.757);
        assert!(rectangular_plate_factor(100.0) > 0.99);
    }

    #[test]
    fn the_plate_table_is_patton_as_dnv_prints_it() {
        // DNV-RP-H103 (2011) Table A-2, rectangular plates: b/a 1.5 -> 0.690, 3.0 -> 0.830,
        // 3.17 -> 0.840, 4.0 -> 0.872; halfway between 1.25 (0.642) and 1.5: 0.666.
        for (ar, k) in [(1.5, 0.690), (3.0, 0.830), (3.17, 0.840), (4.0, 0.872), (1.375, 0.666)] {
            assert!((rectangular_plate_factor(ar) - k).abs() < 1e-12, "AR {ar}: {}", rectangular_plate_factor(ar));
        }
    }

    #[test]
    fn a_disks_rotations_lose_less_and_more_than_its_translation() {
        // Circular disk of radius a (Lamb): normal 8/3 rho a^3 against strip theory's
        // 4/3 pi rho a^3 (2/pi); about a diameter 16/45 rho a^5 against 2/15 pi rho a^5 along the
        // strips (8/(3 pi)) and 4/15 pi rho a^5 across them (4/(3 pi)): ratios 4/3 and 2/3.
        let (long, short) = elliptic_plate_rotation_ratios(1.0);
        assert!(rel(long, 4.0 / 3.0) < 1e-5, "{long}");
        assert!(rel(short, 2.0 / 3.0) < 1e-5, "{short}");
        // A long plate is strip theory in every direction.
        let (long, short) = elliptic_plate_rotation_ratios(1000.0);
        assert!(rel(long, 1.0) < 1e-3 && rel(short, 1.0) < 1e-3, "{long} {short}");
        assert_eq!(elliptic_plate_rotation_ratios(0.25), elliptic_plate_rotation_ratios(4.0));
        // A square plate, chord = span = 0.1 m, in water: k = 0.579; about the span axis z
        // 0.579 * 4/3 * pi 1000 0.1^5 / 128 = 1.894773e-4 kg m^2, about the chord axis x
        // 0.579 * 2/3 * pi 1000 0.1^5 / 48 = 2.526364e-4 kg m^2.
        let m = flat_plate(1000.0, 0.1, 0.1, PlateFactors::rectangle(1.0));
        assert!(rel(m.translational.y, 0.579 * PI * 1000.0 * 1e-3 / 4.0) < 1e-12);
        assert!(rel(m.rotational.z, 1.894_773e-4) < 1e-5, "{}", m.rotational.z);
        assert!(rel(m.rotational.x, 2.526_364e-4) < 1e-5, "{}", m.rotational.x);
    }

    #[test]
    fn a_plate_turned_to_other_axes_keeps_its_strip_theory_terms() {
        // A horizontal fin (normal z, span y, chord x), chord 0.04, span 0.06, k = 1:
        // normal pi 1000 0.04^2 0.06 / 4 = 0.0753982 kg; about the chord axis x
        // pi 1000 0.04^2 0.06^3 / 48 = 2.26195e-5 kg m^2; about the span axis y
        // pi 1000 0.04^4 0.06 / 128 = 3.76991e-6 kg m^2; nothing in the plane or about the normal.
        let m = flat_plate_oriented(1000.0, 0.04, 0.06, PlateFactors::STRIP, Axis::Z, Axis::Y).expect("two axes");
        assert!((m.translational.z - 0.075_398_2).abs() < 1e-7);
        assert_eq!((m.translational.x, m.translational.y), (0.0, 0.0));
        assert!((m.rotational.x - 2.261_95e-5).abs() < 1e-10);
        assert!((m.rotational.y - 3.769_91e-6).abs() < 1e-11);
        assert_eq!(m.rotational.z, 0.0);
        assert_eq!(flat_plate_oriented(1000.0, 0.04, 0.06, PlateFactors::STRIP, Axis::X, Axis::X), None);
    }

    #[test]
    fn semi_axes_outside_f64s_squares_give_nan_at_once() {
        assert!(ellipsoid_kappa(DVec3::new(0.1, 0.02, 5e-301)).is_nan());
        assert!(ellipsoid_kappa(DVec3::new(1e200, 1.0, 1.0)).is_nan());
        assert!(ellipsoid(1000.0, DVec3::new(0.1, 0.02, 5e-301)).translational.is_nan());
    }

    #[test]
    fn a_plate_longer_in_chord_than_in_span_is_cut_across_its_chord() {
        // Chord 0.5 m along x, span 0.1 m along z, k = 1: the strips run along the chord, each a
        // 2D plate of width 0.1: M_a = pi 1000 0.1^2 0.5 / 4 = 3.926991 kg (chord^2 would give
        // 5 times that); about the chord axis x pi 1000 0.1^4 0.5 / 128 = 1.227185e-3 kg m^2;
        // about the span axis z pi 1000 0.1^2 0.5^3 / 48 = 8.181231e-2 kg m^2. The same plate
        // turned (chord and span swapped) has the same numbers on the swapped axes.
        let m = flat_plate(1000.0, 0.5, 0.1, PlateFactors::STRIP);
        assert!(rel(m.translational.y, 3.926_991) < 1e-6, "{}", m.translational.y);
        assert!(rel(m.rotational.x, 1.227_185e-3) < 1e-6, "{}", m.rotational.x);
        assert!(rel(m.rotational.z, 8.181_231e-2) < 1e-6, "{}", m.rotational.z);
        let turned = flat_plate(1000.0, 0.1, 0.5, PlateFactors::STRIP);
        assert_eq!(turned.translational, m.translational);
        assert_eq!((turned.rotational.x, turned.rotational.z), (m.rotational.z, m.rotational.x));
    }

    #[test]
    fn munk_moment_turns_a_slender_body_broadside() {
        // Spheroid moving at 45 deg between its long axis x and y: M11 v has more y than v,
        // and -v x (M11 v) yaws the body away from the flow (positive z torque for v = (1, 1, 0)
        // with m_y > m_x means -(m_y - m_x) about z).
        let m = prolate_spheroid(1000.0, 0.25, 0.05);
        let w = kirchhoff_velocity_terms(&m, DVec3::new(1.0, 1.0, 0.0), DVec3::ZERO);
        let expected = -(m.translational.y - m.translational.x);
        assert!((w.torque.z - expected).abs() < 1e-12);
        assert!(w.force.length() == 0.0);
    }
}
