//! Blade-element fins (`docs/physics.md` section 3).
//!
//! A fin is cut into strips along its span. Each strip sees its own velocity
//! `v_j = v + omega x r_j` relative to the water (the fin's own rotation included), with its
//! spanwise component removed first (cross-flow principle). With `n` the fin's unit normal and
//! `alpha = asin(|v_hat . n|)` in [0, 90 deg], the strip's drag is `1/2 rho C_D |v_j|^2 dA` along
//! `-v_hat` and its lift `1/2 rho C_L |v_j|^2 dA` along `e_L = -sign(v_hat . n) n_perp / |n_perp|`,
//! `n_perp = n - (n . v_hat) v_hat`, so that the normal force always opposes the normal velocity;
//! broadside (`|n_perp| -> 0`) the lift is zero.
//!
//! The chord is resolved too (`docs/physics.md` section 3.3): along a strip's chord, at offset `x`
//! from its mid-chord, the normal velocity is `v_n + omega_s x` (`omega_s` the rotation about the
//! span) while the chordwise velocity is the same everywhere, so a fin turning about its span
//! (feathering, a flipper's pitch) meets the water with its leading and trailing halves moving
//! opposite ways. Each strip's chord is cut where its normal velocity changes sign, and each piece
//! is integrated by 3-point Gauss-Legendre quadrature (exact for a quintic): each Gauss point is an
//! element with its own velocity, angle of attack, lift and drag, at its own place on the chord.
//! A plate turning about its mid-chord in still water then feels exactly
//! `tau = -rho C_N b c^4 omega |omega| / 64`.

use crate::kinematics::BodyVelocity;
use crate::wrench::Wrench;
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// How a strip's lift and drag coefficients follow its angle of attack `alpha` in [0, 90 deg].
#[derive(Clone, Debug, PartialEq)]
pub enum CoefficientLaw {
    /// Flat plate, normal-force model: `C_L = C_N,max sin a cos a`,
    /// `C_D = C_D0 cos^2 a + C_N,max sin^2 a` (Hoerner; `C_N,max` 2 for a 2D plate, about 1.2 at
    /// low aspect ratio, about 3.4 for a revolving fin with a leading-edge vortex).
    FlatPlate {
        /// Peak normal-force coefficient.
        cn_max: f64,
        /// Drag at zero incidence.
        cd0: f64,
    },
    /// Thin airfoil of finite aspect ratio below stall, `C_L = 2 pi a AR / (AR + 2)`,
    /// `C_D = C_D0 + C_L^2 / (pi e AR)`, blended linearly into the flat-plate law over the 5 deg
    /// past the stall angle (Anderson, *Fundamentals of Aerodynamics*, 5.3).
    ThinAirfoil {
        /// Aspect ratio.
        aspect_ratio: f64,
        /// Drag at zero lift.
        cd0: f64,
        /// Oswald efficiency.
        oswald: f64,
        /// Stall angle, rad.
        stall: f64,
        /// The plate law's peak normal-force coefficient past stall.
        cn_max: f64,
    },
    /// Paper 002's law as it should be read: the normal and tangential coefficients of the fit to
    /// Dickinson's revolving-wing data (Deng et al. 2006), `C_N = 3.4 sin a`,
    /// `C_T = 0.4 cos^2(2a)` for `a <= 45 deg` and 0 above; `C_L = C_N cos a - C_T sin a`,
    /// `C_D = C_N sin a + C_T cos a`.
    Labriform,
    /// Paper 002's eq. 21 as printed, `C_L = 3.4 sin a`, `C_D = 0.4 cos^2(2a)`: lift 3.4 on a
    /// broadside plate and no drag at 45 deg. Kept only for comparison with the paper.
    LabriformAsPrinted,
    /// A table of `(alpha, C_L, C_D)` rows, alpha in rad and increasing; linear between rows,
    /// held beyond the ends.
    Table(Vec<(f64, f64, f64)>),
    /// One law where the water meets the fin's front face (the side its normal points to: the
    /// element moves along `+n` through the water) and another where it meets its back: a cupped
    /// fin drags more concave side first (Hoerner 1965, ch. 3: a hollow hemisphere has
    /// `C_D = 1.42` concave side first, 0.38 convex side first, a flat disk 1.17).
    Sided {
        /// Where the water meets the front face.
        front: Box<CoefficientLaw>,
        /// Where it meets the back face.
        back: Box<CoefficientLaw>,
    },
    /// A law's lift and drag coefficients, both times `factor`.
    Scaled {
        /// The law.
        law: Box<CoefficientLaw>,
        /// The factor (at least 0).
        factor: f64,
    },
}

/// The face of a fin the water meets: the one its normal points out of, or the other.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    /// The side the normal points to.
    Front,
    /// The other side.
    Back,
}

impl CoefficientLaw {
    /// `(C_L, C_D)` at angle of attack `alpha` (rad, in [0, pi/2]) with the water meeting the
    /// fin's face `face` (which only [`CoefficientLaw::Sided`] tells apart).
    #[must_use]
    pub fn coefficients(&self, alpha: f64, face: Face) -> (f64, f64) {
        let plate = |cn_max: f64, cd0: f64| {
            let (s, c) = alpha.sin_cos();
            (cn_max * s * c, cd0 * c * c + cn_max * s * s)
        };
        match self {
            CoefficientLaw::FlatPlate { cn_max, cd0 } => plate(*cn_max, *cd0),
            CoefficientLaw::ThinAirfoil { aspect_ratio, cd0, oswald, stall, cn_max } => {
                let attached = |a: f64| {
                    let cl = 2.0 * PI * a * aspect_ratio / (aspect_ratio + 2.0);
                    (cl, cd0 + cl * cl / (PI * oswald * aspect_ratio))
                };
                let blend = 5f64.to_radians();
                if alpha <= *stall {
                    attached(alpha)
                } else if alpha >= stall + blend {
                    plate(*cn_max, *cd0)
                } else {
                    let u = (alpha - stall) / blend;
                    let ((l0, d0), (l1, d1)) = (attached(alpha), plate(*cn_max, *cd0));
                    (l0 + u * (l1 - l0), d0 + u * (d1 - d0))
                }
            }
            CoefficientLaw::Labriform => {
                let cn = 3.4 * alpha.sin();
                let ct = if alpha <= FRAC_PI_4 { 0.4 * (2.0 * alpha).cos().powi(2) } else { 0.0 };
                let (s, c) = alpha.sin_cos();
                (cn * c - ct * s, cn * s + ct * c)
            }
            CoefficientLaw::LabriformAsPrinted => (3.4 * alpha.sin(), 0.4 * (2.0 * alpha).cos().powi(2)),
            CoefficientLaw::Table(rows) => {
                let Some(first) = rows.first() else { return (0.0, 0.0) };
                if alpha <= first.0 {
                    return (first.1, first.2);
                }
                for w in rows.windows(2) {
                    if alpha <= w[1].0 {
                        let u = (alpha - w[0].0) / (w[1].0 - w[0].0);
                        return (w[0].1 + u * (w[1].1 - w[0].1), w[0].2 + u * (w[1].2 - w[0].2));
                    }
                }
                let last = rows[rows.len() - 1];
                (last.1, last.2)
            }
            CoefficientLaw::Sided { front, back } => match face {
                Face::Front => front.coefficients(alpha, face),
                Face::Back => back.coefficients(alpha, face),
            },
            CoefficientLaw::Scaled { law, factor } => {
                let (cl, cd) = law.coefficients(alpha, face);
                (factor * cl, factor * cd)
            }
        }
    }
}

/// A fin's outline in its own plane, as chord against distance from the root along the span.
#[derive(Clone, Debug, PartialEq)]
pub enum Planform {
    /// Constant chord.
    Rectangle {
        /// Span, m.
        span: f64,
        /// Chord, m.
        chord: f64,
    },
    /// Chord varying linearly from root to tip, centred on the span line.
    Trapezoid {
        /// Span, m.
        span: f64,
        /// Chord at the root, m.
        root_chord: f64,
        /// Chord at the tip, m.
        tip_chord: f64,
    },
    /// A convex or concave polygon `(s, c)`: `s` along the span from the root, `c` along the
    /// chord from the span line; each strip takes the polygon's extent along `c` at its `s`.
    Polygon(Vec<(f64, f64)>),
}

impl Planform {
    /// The span, m.
    #[must_use]
    pub fn span(&self) -> f64 {
        match self {
            Planform::Rectangle { span, .. } | Planform::Trapezoid { span, .. } => *span,
            Planform::Polygon(points) => {
                let (lo, hi) =
                    points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(p.0), h.max(p.0)));
                (hi - lo).max(0.0)
            }
        }
    }

    /// `(chord, mid-chord offset)` at distance `s` from the root.
    #[must_use]
    pub fn chord_at(&self, s: f64) -> (f64, f64) {
        match self {
            Planform::Rectangle { chord, .. } => (*chord, 0.0),
            Planform::Trapezoid { span, root_chord, tip_chord } => {
                (root_chord + (tip_chord - root_chord) * s / span, 0.0)
            }
            Planform::Polygon(points) => {
                // Crossings of the polygon's edges with the line at s.
                let mut crossings = Vec::new();
                for i in 0..points.len() {
                    let (a, b) = (points[i], points[(i + 1) % points.len()]);
                    if (a.0 <= s && b.0 > s) || (b.0 <= s && a.0 > s) {
                        crossings.push(a.1 + (s - a.0) / (b.0 - a.0) * (b.1 - a.1));
                    }
                }
                crossings.sort_by(f64::total_cmp);
                let chord: f64 = crossings.chunks(2).filter(|c| c.len() == 2).map(|c| c[1] - c[0]).sum();
                let mid = match (crossings.first(), crossings.last()) {
                    (Some(lo), Some(hi)) => 0.5 * (lo + hi),
                    _ => 0.0,
                };
                (chord, mid)
            }
        }
    }

    /// The planform's area by `n` strips, m^2.
    #[must_use]
    pub fn area(&self, n: usize) -> f64 {
        let ds = self.span() / n as f64;
        (0..n).map(|j| self.chord_at((j as f64 + 0.5) * ds).0 * ds).sum()
    }
}

/// One strip of a fin: its centre (body frame, relative to the link's centre of mass) and area.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeStrip {
    /// Centre, m.
    pub centre: DVec3,
    /// Area, m^2.
    pub area: f64,
    /// Width along the span, m (the strip's chord is `area / width`).
    pub width: f64,
}

/// A blade-element fin on a link.
#[derive(Clone, Debug, PartialEq)]
pub struct BladeFin {
    /// Strips along the span.
    pub strips: Vec<BladeStrip>,
    /// Unit normal of the fin's plane, body frame.
    pub normal: DVec3,
    /// Unit span direction, body frame.
    pub span_axis: DVec3,
    /// Coefficient law.
    pub law: CoefficientLaw,
}

impl BladeFin {
    /// A fin of this planform whose root sits at `root` (body frame, relative to the centre of
    /// mass), its span along `span_axis` and its normal `normal` (both unit, perpendicular), cut
    /// into `n` strips; the chord runs along `normal x span_axis`.
    #[must_use]
    pub fn new(
        planform: &Planform,
        root: DVec3,
        span_axis: DVec3,
        normal: DVec3,
        law: CoefficientLaw,
        n: usize,
    ) -> Self {
        let chord_axis = normal.cross(span_axis);
        let ds = planform.span() / n as f64;
        let strips = (0..n)
            .map(|j| {
                let s = (j as f64 + 0.5) * ds;
                let (chord, mid) = planform.chord_at(s);
                BladeStrip { centre: root + span_axis * s + chord_axis * mid, area: chord * ds, width: ds }
            })
            .filter(|s| s.area > 0.0)
            .collect();
        Self { strips, normal, span_axis, law }
    }

    /// The fin's wrench about the link's centre of mass, body frame, for body-frame velocity `v`
    /// relative to the water: the sum of [`Self::forces`].
    #[must_use]
    pub fn wrench(&self, density: f64, v: &BodyVelocity) -> Wrench {
        let forces = self.forces(density, v);
        forces.lift + forces.drag
    }

    /// The fin's lift and drag, each summed over the strips as a wrench about the link's centre of
    /// mass, body frame, for body-frame velocity `v` relative to the water (the module's
    /// equations: drag along `-v_hat`, lift along `e_L`), each strip's chord cut where its
    /// normal velocity changes sign and each piece integrated by 3-point Gauss-Legendre.
    #[must_use]
    pub fn forces(&self, density: f64, v: &BodyVelocity) -> FinForces {
        let mut total = FinForces { lift: Wrench::ZERO, drag: Wrench::ZERO };
        for strip in &self.strips {
            self.chord_elements(strip, v, |point, area| self.add_element(density, v, point, area, &mut total));
        }
        total
    }

    /// The quadrature elements `(point, area)` of a strip's chord for body velocity `v`: the chord
    /// `[-c/2, c/2]` about the strip's centre along `normal x span_axis`, cut where the normal
    /// velocity `v_n + omega_s x` changes sign (the integrand's kink), each piece by 3-point
    /// Gauss-Legendre (nodes `0, +-sqrt(3/5)`, weights `8/9, 5/9` on `[-1, 1]`).
    fn chord_elements(&self, strip: &BladeStrip, v: &BodyVelocity, mut element: impl FnMut(DVec3, f64)) {
        const NODES: [(f64, f64); 3] =
            [(-0.774_596_669_241_483_4, 5.0 / 9.0), (0.0, 8.0 / 9.0), (0.774_596_669_241_483_4, 5.0 / 9.0)];
        let chord_axis = self.normal.cross(self.span_axis);
        let half = 0.5 * strip.area / strip.width;
        let normal_speed = v.at_point(strip.centre).dot(self.normal);
        let slope = v.angular.dot(self.span_axis);
        let kink = if slope != 0.0 { -normal_speed / slope } else { f64::INFINITY };
        let mut pieces = [(-half, half), (0.0, 0.0)];
        if kink.abs() < half {
            pieces = [(-half, kink), (kink, half)];
        }
        for (lo, hi) in pieces {
            let (mid, radius) = (0.5 * (lo + hi), 0.5 * (hi - lo));
            if radius <= 0.0 {
                continue;
            }
            for (node, weight) in NODES {
                element(strip.centre + chord_axis * (mid + radius * node), strip.width * weight * radius);
            }
        }
    }

    /// Adds one element's lift and drag (area `area` at `point`, body frame) to `total`.
    fn add_element(&self, density: f64, v: &BodyVelocity, point: DVec3, area: f64, total: &mut FinForces) {
        let mut vj = v.at_point(point);
        vj -= self.span_axis * vj.dot(self.span_axis);
        let speed2 = vj.length_squared();
        if speed2 < 1e-18 {
            return;
        }
        let v_hat = vj / speed2.sqrt();
        let normal_component = v_hat.dot(self.normal);
        let alpha = normal_component.abs().clamp(0.0, 1.0).asin().min(FRAC_PI_2);
        let face = if normal_component < 0.0 { Face::Back } else { Face::Front };
        let (cl, cd) = self.law.coefficients(alpha, face);
        let q = 0.5 * density * speed2 * area;
        total.drag += Wrench::force_at(-cd * q * v_hat, point);
        let n_perp = self.normal - normal_component * v_hat;
        if n_perp.length() > 1e-9 {
            let lift = -normal_component.signum() * cl * q * n_perp.normalize();
            total.lift += Wrench::force_at(lift, point);
        }
    }
}

/// A fin's lift and drag, each about the link's centre of mass (see [`BladeFin::forces`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FinForces {
    /// The strips' lift, normal to their flow.
    pub lift: Wrench,
    /// The strips' drag, against their flow.
    pub drag: Wrench,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fin(law: CoefficientLaw) -> BladeFin {
        BladeFin::new(&Planform::Rectangle { span: 0.1, chord: 0.05 }, DVec3::ZERO, DVec3::Y, DVec3::X, law, 10)
    }

    #[test]
    fn a_broadside_plate_feels_pure_drag() {
        // Flow along the normal: alpha = 90 deg, C_D = C_N,max = 2: F = 1/2 1000 2 1 0.005 = 5 N.
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 });
        let w = f.wrench(1000.0, &BodyVelocity { linear: DVec3::new(1.0, 0.0, 0.0), angular: DVec3::ZERO });
        assert!((w.force - DVec3::new(-5.0, 0.0, 0.0)).length() < 1e-9, "{:?}", w.force);
    }

    #[test]
    fn a_sided_fin_feels_its_front_law_moving_along_its_normal_and_its_back_law_the_other_way() {
        // The fin of the test above, with C_N,max = 2 in front and 0.5 behind: 5 N moving along +x
        // (its normal), 1/2 1000 0.5 1 0.005 = 1.25 N moving along -x.
        let law = CoefficientLaw::Sided {
            front: Box::new(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.0 }),
            back: Box::new(CoefficientLaw::FlatPlate { cn_max: 0.5, cd0: 0.0 }),
        };
        let f = fin(law);
        let push = |x: f64| f.wrench(1000.0, &BodyVelocity { linear: DVec3::new(x, 0.0, 0.0), angular: DVec3::ZERO });
        assert!((push(1.0).force - DVec3::new(-5.0, 0.0, 0.0)).length() < 1e-9);
        assert!((push(-1.0).force - DVec3::new(1.25, 0.0, 0.0)).length() < 1e-9);
    }

    #[test]
    fn the_normal_force_opposes_the_normal_velocity() {
        // At 20 deg incidence the force's normal component opposes the normal velocity.
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 });
        let a = 20f64.to_radians();
        let v = DVec3::new(a.sin(), 0.0, a.cos());
        let w = f.wrench(1000.0, &BodyVelocity { linear: v, angular: DVec3::ZERO });
        assert!(w.force.x < 0.0 && w.force.z < 0.0, "{:?}", w.force);
        let flipped = f.wrench(1000.0, &BodyVelocity { linear: DVec3::new(-v.x, 0.0, v.z), angular: DVec3::ZERO });
        assert!(flipped.force.x > 0.0, "{:?}", flipped.force);
    }

    #[test]
    fn lift_and_drag_split_at_thirty_degrees() {
        // |v| = 1 at 30 deg to the plane: C_L = 2 sin30 cos30 = 0.866025, C_D = 0.02 cos^2 30 +
        // 2 sin^2 30 = 0.515; q A = 1/2 1000 1 0.005 = 2.5 N. Drag 1.2875 N along -v_hat =
        // -(0.5, 0, 0.866025), i.e. (-0.64375, 0, -1.115008); lift 2.165064 N along
        // e_L = (-0.866025, 0, 0.5), i.e. (-1.875, 0, 1.082532).
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 });
        let v = BodyVelocity { linear: DVec3::new(0.5, 0.0, 3f64.sqrt() / 2.0), angular: DVec3::ZERO };
        let forces = f.forces(1000.0, &v);
        assert!((forces.lift.force - DVec3::new(-1.875, 0.0, 1.082532)).length() < 1e-6, "{:?}", forces.lift);
        assert!((forces.drag.force - DVec3::new(-0.64375, 0.0, -1.115008)).length() < 1e-6, "{:?}", forces.drag);
        assert_eq!(f.wrench(1000.0, &v), forces.lift + forces.drag);
    }

    #[test]
    fn spanwise_flow_is_removed() {
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 });
        let w = f.wrench(1000.0, &BodyVelocity { linear: DVec3::new(0.0, 3.0, 0.0), angular: DVec3::ZERO });
        assert_eq!(w, Wrench::ZERO);
    }

    #[test]
    fn a_spinning_fin_pushes_with_its_tip() {
        // Rotating about z through the root at w: strip speed w s, force sum 1/2 rho C_D w^2 c
        // integral s^2 ds = 1/2 1000 2 4 0.05 (0.1^3 / 3) = 0.13333 N (10 strips: midpoint rule
        // gives 0.1^3/3 - 0.1^3/(12*100)); the strips move along -x, so the force points +x.
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 });
        let w = f.wrench(1000.0, &BodyVelocity { linear: DVec3::ZERO, angular: DVec3::new(0.0, 0.0, 2.0) });
        let exact = 0.5 * 1000.0 * 2.0 * 4.0 * 0.05 * (1e-3 / 3.0 - 1e-3 / 1200.0);
        assert!((w.force.x - exact).abs() < 1e-9, "{} vs {exact}", w.force.x);
    }

    #[test]
    fn a_plate_turning_about_its_mid_chord_feels_the_drag_moment_of_its_halves() {
        // Span 0.1 along y, chord 0.05 along z (normal x), turning at 2 rad/s about the span:
        // the element at z moves along x at 2 z (alpha = 90 deg, C_D = C_N = 2), so
        // tau_y = -1/2 rho C_N b w|w| integral z^2 |z| dz = -rho C_N b c^4 w|w| / 64
        // = -1000 2 0.1 0.05^4 4 / 64 = -7.8125e-5 N m; the two halves' forces cancel.
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 });
        let w = f.wrench(1000.0, &BodyVelocity { linear: DVec3::ZERO, angular: DVec3::new(0.0, 2.0, 0.0) });
        assert!((w.torque.y + 7.8125e-5).abs() < 1e-15, "{:?}", w.torque);
        assert!(w.force.length() < 1e-15 && w.torque.x.abs() < 1e-15 && w.torque.z.abs() < 1e-15, "{w:?}");
        // Turning the other way reverses it.
        let back = f.wrench(1000.0, &BodyVelocity { linear: DVec3::ZERO, angular: DVec3::new(0.0, -2.0, 0.0) });
        assert!((back.torque.y - 7.8125e-5).abs() < 1e-15, "{:?}", back.torque);
    }

    #[test]
    fn a_plate_moving_along_its_chord_while_it_turns_meets_the_water_at_each_elements_angle() {
        // The plate above, moving at 0.08 m/s along its chord (z) while turning at 2 rad/s about
        // its span: the element at z sees (2 z, 0, 0.08), speed 2 sqrt(0.04^2 + z^2), and, with no
        // drag at zero incidence, a force normal to the plate, -1/2 rho C_N |v| v_n per area.
        // tau_y = -1/2 rho C_N b w|w| integral z^2 sqrt(R^2 + z^2) dz (R = 0.04), with
        // integral_0^X = X (2 X^2 + R^2) sqrt(X^2 + R^2) / 8 - R^4 asinh(X / R) / 8
        // = 2.3126099e-7 m^4 at X = 0.025: tau_y = -1000 0.1 4 2 2.3126099e-7 = -1.8500879e-4 N m.
        // 3-point Gauss on each half errs by 2.5e-6 relative (worked with the same formula).
        let f = fin(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.0 });
        let v = BodyVelocity { linear: DVec3::new(0.0, 0.0, 0.08), angular: DVec3::new(0.0, 2.0, 0.0) };
        let w = f.wrench(1000.0, &v);
        assert!((w.torque.y / -1.850_087_9e-4 - 1.0).abs() < 1e-5, "{:?}", w.torque);
        assert!(w.force.length() < 1e-12, "the halves cancel: {:?}", w.force);
        // A single element at the mid-chord would see alpha = 0 and no force at all.
    }

    #[test]
    fn coefficient_laws_by_hand() {
        // Deng's fit at 30 deg: C_N = 1.7, C_T = 0.4 * 0.25 = 0.1; C_L = 1.7 cos 30 - 0.1 sin 30
        // = 1.422243, C_D = 1.7 sin 30 + 0.1 cos 30 = 0.936603.
        let (cl, cd) = CoefficientLaw::Labriform.coefficients(30f64.to_radians(), Face::Front);
        assert!((cl - 1.422_243).abs() < 1e-6 && (cd - 0.936_603).abs() < 1e-6);
        // Broadside: the fit gives no lift and C_D = 3.4; the printed form, lift 3.4 and no drag.
        let (cl, cd) = CoefficientLaw::Labriform.coefficients(FRAC_PI_2, Face::Front);
        assert!(cl.abs() < 1e-12 && (cd - 3.4).abs() < 1e-12);
        assert!((CoefficientLaw::LabriformAsPrinted.coefficients(FRAC_PI_2, Face::Front).0 - 3.4).abs() < 1e-12);
        // Thin airfoil, AR = 4, 5 deg: C_L = 2 pi 0.087266 * 4/6 = 0.365540.
        let foil = CoefficientLaw::ThinAirfoil {
            aspect_ratio: 4.0,
            cd0: 0.01,
            oswald: 0.9,
            stall: 15f64.to_radians(),
            cn_max: 1.2,
        };
        let (cl, cd) = foil.coefficients(5f64.to_radians(), Face::Front);
        assert!((cl - 0.365_540).abs() < 1e-6);
        assert!((cd - (0.01 + 0.365_540f64.powi(2) / (PI * 0.9 * 4.0))).abs() < 1e-6);
        // Past stall and blend it is the plate.
        let plate = CoefficientLaw::FlatPlate { cn_max: 1.2, cd0: 0.01 };
        assert_eq!(
            foil.coefficients(40f64.to_radians(), Face::Back),
            plate.coefficients(40f64.to_radians(), Face::Back)
        );
        // A table, halfway between rows.
        let table = CoefficientLaw::Table(vec![(0.0, 0.0, 0.1), (0.2, 1.0, 0.3)]);
        assert_eq!(table.coefficients(0.1, Face::Front), (0.5, 0.2));
        // A cupped plate: the front law where the water meets the front, the back law (scaled)
        // behind: broadside 2.0 in front, 0.5 x 2.0 = 1.0 behind.
        let plate = || Box::new(CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.0 });
        let cupped = CoefficientLaw::Sided {
            front: plate(),
            back: Box::new(CoefficientLaw::Scaled { law: plate(), factor: 0.5 }),
        };
        assert_eq!(cupped.coefficients(FRAC_PI_2, Face::Front).1, 2.0);
        assert_eq!(cupped.coefficients(FRAC_PI_2, Face::Back).1, 1.0);
    }

    #[test]
    fn planform_areas_by_hand() {
        let trapezoid = Planform::Trapezoid { span: 0.1, root_chord: 0.06, tip_chord: 0.02 };
        assert!((trapezoid.area(50) - 0.004).abs() < 1e-12);
        // A triangle (0,0)-(0.1,0)-(0,0.05): area 0.0025; concave L-shape 0.1 x 0.02 plus 0.02 x 0.04.
        let triangle = Planform::Polygon(vec![(0.0, 0.0), (0.1, 0.0), (0.0, 0.05)]);
        assert!((triangle.area(1000) - 0.0025).abs() < 1e-7);
        let ell = Planform::Polygon(vec![(0.0, 0.0), (0.1, 0.0), (0.1, 0.02), (0.02, 0.02), (0.02, 0.06), (0.0, 0.06)]);
        assert!((ell.area(1000) - (0.1 * 0.02 + 0.02 * 0.04)).abs() < 1e-7);
        assert_eq!(ell.chord_at(0.01), (0.06, 0.03));
    }
}
