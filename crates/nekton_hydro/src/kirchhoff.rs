//! One step of a free body in ideal fluid that keeps what Kirchhoff's equations keep
//! (`docs/physics.md` section 2.10).
//!
//! A rigid body in a fluid at rest, with `M` its generalized mass about its centre of mass in
//! its own frame (its own mass and inertia plus the fluid's added mass, coupling included), has
//! the impulse `(P, L) = M (v, omega)` in its frame, and Kirchhoff's equations (Lamb,
//! *Hydrodynamics*, art. 124; Leonard, *Stability of a bottom-heavy underwater vehicle*,
//! Automatica 33, 1997, eq. 2.4) are
//!
//! ```text
//! dP/dt = P x omega,      dL/dt = L x omega + P x v.
//! ```
//!
//! They keep the energy `1/2 (P, L) . M^-1 (P, L)`, the world impulse `R P` and the world angular
//! impulse `x x R P + R L`. The implicit midpoint rule on them keeps the energy exactly, being a
//! quadratic invariant (Hairer, Lubich and Wanner, *Geometric Numerical Integration*, 2nd ed.,
//! Theorem IV.2.1), and its linear step is `P+ = C^T P` with `C` the Cayley transform
//! `(I - h/2 w^)^-1 (I + h/2 w^)` of the midpoint angular velocity: turning the body by
//! `R+ = R C` keeps `R P` exactly. With `S = I - h/2 w^`, the angular step
//! `S^T L+ - S L = h P_m x v_m` keeps `x x R P + R L` exactly when the centre of mass moves by
//! `dx = h R S^T v_m / det S` (worked in `docs/physics.md` section 2.10; `det S = 1 + h^2 |w|^2 / 4`).

use glam::{DMat3, DQuat, DVec3};

/// A body's generalized mass about its centre of mass, in its own frame: the symmetric 6x6
/// `[[linear, coupling], [coupling^T, angular]]` (kg, kg m, kg m^2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralizedMass {
    /// Mass for translation (the body's own mass on the diagonal plus `M11`), kg.
    pub linear: DMat3,
    /// `M12`: the impulse that a rotation makes, kg m.
    pub coupling: DMat3,
    /// Inertia for rotation (the body's own plus `M22`), kg m^2.
    pub angular: DMat3,
}

impl GeneralizedMass {
    /// `(P, L) = M (v, omega)`.
    #[must_use]
    pub fn impulse(&self, v: DVec3, omega: DVec3) -> (DVec3, DVec3) {
        (self.linear * v + self.coupling * omega, self.coupling.transpose() * v + self.angular * omega)
    }

    /// `(v, omega) = M^-1 (P, L)`, by the Schur complement of the linear block; `None` when a
    /// block is singular.
    #[must_use]
    pub fn velocity(&self, p: DVec3, l: DVec3) -> Option<(DVec3, DVec3)> {
        let linear_inverse = invert(self.linear)?;
        let c = self.coupling;
        let schur = invert(self.angular - c.transpose() * linear_inverse * c)?;
        let omega = schur * (l - c.transpose() * (linear_inverse * p));
        let v = linear_inverse * (p - c * omega);
        Some((v, omega))
    }

    /// The kinetic energy `1/2 (v, omega) . M (v, omega)`, J.
    #[must_use]
    pub fn energy(&self, v: DVec3, omega: DVec3) -> f64 {
        let (p, l) = self.impulse(v, omega);
        0.5 * (p.dot(v) + l.dot(omega))
    }
}

fn invert(m: DMat3) -> Option<DMat3> {
    let det = m.determinant();
    let inverse = m.inverse();
    (det != 0.0 && inverse.is_finite()).then_some(inverse)
}

/// One step of Kirchhoff's equations by the implicit midpoint rule, in the body's frame at the
/// start of the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MidpointStep {
    /// The impulse at the end of the step, `(P+, L+)`, in the body's frame at the end.
    pub impulse: (DVec3, DVec3),
    /// The body's turn over the step, `C` (so `R+ = R C`).
    pub turn: DQuat,
    /// The centre of mass's displacement in the body's frame at the start, `S^T v_m / det S h`.
    pub shift: DVec3,
    /// The midpoint velocity `(v_m, omega_m)`, body frame.
    pub midpoint: (DVec3, DVec3),
}

/// Largest number of fixed-point sweeps of the midpoint equation; each contracts the error by
/// about `h |omega|` (1e-3 and less at Nekton's steps), so a step needs three or four.
const MAX_SWEEPS: usize = 64;

/// One implicit-midpoint step of length `h` from the impulse `(p, l)` (body frame), with `mass`
/// the generalized mass at the midpoint. The midpoint equation
/// `y+ = y + h f((y + y+) / 2)`, `f(P, L) = (P x omega, L x omega + P x v)`, is solved by
/// fixed-point sweeps until a sweep changes `y+` by less than 1e-15 of `|y|`, or by less than
/// 1e-12 of it and no less than the sweep before (the rounding floor). `None` when the mass is
/// singular or the sweeps do not settle (a step far too long for the body's rotation).
#[must_use]
pub fn midpoint_step(mass: &GeneralizedMass, p: DVec3, l: DVec3, h: f64) -> Option<MidpointStep> {
    let scale = p.length() + l.length();
    let (mut p1, mut l1) = (p, l);
    let mut previous = f64::INFINITY;
    for _ in 0..MAX_SWEEPS {
        let (pm, lm) = (0.5 * (p + p1), 0.5 * (l + l1));
        let (v, omega) = mass.velocity(pm, lm)?;
        let (np, nl) = (p + h * pm.cross(omega), l + h * (lm.cross(omega) + pm.cross(v)));
        let change = (np - p1).length() + (nl - l1).length();
        (p1, l1) = (np, nl);
        if !change.is_finite() {
            return None;
        }
        if change <= 1e-15 * scale || (change <= 1e-12 * scale && change >= previous) {
            return Some(finish(mass, p, l, p1, l1, h));
        }
        previous = change;
    }
    None
}

/// The turn and shift of a solved step, from its midpoint velocity.
fn finish(mass: &GeneralizedMass, p: DVec3, l: DVec3, p1: DVec3, l1: DVec3, h: f64) -> MidpointStep {
    let (v, omega) = mass.velocity(0.5 * (p + p1), 0.5 * (l + l1)).unwrap_or((DVec3::ZERO, DVec3::ZERO));
    // The Cayley transform of `h omega^` is the turn by 2 atan(h |omega| / 2) about omega, the
    // unit quaternion (1, h omega / 2) / |(1, h omega / 2)|.
    let half = 0.5 * h * omega;
    let turn = DQuat::from_xyzw(half.x, half.y, half.z, 1.0).normalize();
    let shift = h * (v + half.cross(v)) / (1.0 + half.length_squared());
    MidpointStep { impulse: (p1, l1), turn, shift, midpoint: (v, omega) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::added_mass;

    /// The soak's ellipsoid (semi-axes 0.1 x 0.03 x 0.02 m, neutrally buoyant: 0.2513274 kg),
    /// its own inertia `m/5 (b^2 + c^2, ...)` plus the exact ellipsoid's added mass.
    fn ellipsoid() -> GeneralizedMass {
        let (a, b, c) = (0.1, 0.03, 0.02);
        let m = 0.2513274;
        let added = added_mass::ellipsoid(1000.0, DVec3::new(a, b, c));
        let own = DVec3::new(b * b + c * c, a * a + c * c, a * a + b * b) * (m / 5.0);
        GeneralizedMass {
            linear: DMat3::from_diagonal(DVec3::splat(m) + added.translational),
            coupling: DMat3::ZERO,
            angular: DMat3::from_diagonal(own + added.rotational),
        }
    }

    /// A tapered link's generalized mass, with a coupling (made up: symmetric and positive
    /// definite is all the step needs).
    fn coupled() -> GeneralizedMass {
        GeneralizedMass {
            linear: DMat3::from_diagonal(DVec3::new(0.3, 0.9, 1.1)),
            coupling: DMat3::from_cols_array(&[0.0, 0.0, 0.01, 0.0, 0.0, 0.0, -0.02, 0.0, 0.0]),
            angular: DMat3::from_diagonal(DVec3::new(2e-4, 9e-4, 1.1e-3)),
        }
    }

    /// Steps `n` times from `(v, omega)` at the origin, unturned, and returns the largest relative
    /// change of the energy, the world impulse and the world angular impulse (the last relative to
    /// the size of its terms, `|x| |p| + |R L|`: `x x R P` grows as the body travels).
    fn drift(mass: &GeneralizedMass, v: DVec3, omega: DVec3, h: f64, n: usize) -> (f64, f64, f64) {
        let (mut p, mut l) = mass.impulse(v, omega);
        let (mut x, mut r) = (DVec3::ZERO, DQuat::IDENTITY);
        let e0 = mass.energy(v, omega);
        let world = |x: DVec3, r: DQuat, p: DVec3, l: DVec3| (r * p, x.cross(r * p) + r * l);
        let (p0, h0) = world(x, r, p, l);
        let (mut de, mut dp, mut dh) = (0.0_f64, 0.0_f64, 0.0_f64);
        for _ in 0..n {
            let step = midpoint_step(mass, p, l, h).expect("a step");
            x += r * step.shift;
            r = (r * step.turn).normalize();
            (p, l) = step.impulse;
            let (v, omega) = mass.velocity(p, l).expect("invertible");
            de = de.max((mass.energy(v, omega) - e0).abs() / e0);
            let (pw, hw) = world(x, r, p, l);
            dp = dp.max((pw - p0).length() / p0.length());
            dh = dh.max((hw - h0).length() / (x.length() * p0.length() + h0.length()));
        }
        (de, dp, dh)
    }

    #[test]
    fn the_generalized_velocity_inverts_the_impulse() {
        let m = coupled();
        let (v, omega) = (DVec3::new(0.1, -0.2, 0.05), DVec3::new(0.3, 0.1, -0.7));
        let (p, l) = m.impulse(v, omega);
        let (v1, omega1) = m.velocity(p, l).expect("invertible");
        assert!((v1 - v).length() < 1e-14 && (omega1 - omega).length() < 1e-12, "{v1} {omega1}");
    }

    #[test]
    fn a_free_ellipsoid_keeps_its_energy_and_impulses_to_rounding() {
        // The soak's motion (0.04 m/s along and across, turning 0.5 rad/s about a tilted axis),
        // 1e5 steps of 1 ms: what the step keeps exactly in exact arithmetic is kept to a few
        // 1e-13 (rounding of 1e5 steps); the explicit Munk moment this replaces gained 3e-3 here.
        let (de, dp, dh) =
            drift(&ellipsoid(), DVec3::new(0.037, 0.010, 0.0001), DVec3::new(0.53, 0.022, 0.074), 1e-3, 100_000);
        assert!(de < 1e-11 && dp < 1e-11 && dh < 1e-11, "energy {de:e}, impulse {dp:e}, angular impulse {dh:e}");
    }

    #[test]
    fn a_coupled_body_keeps_its_energy_and_impulses_to_rounding() {
        let (de, dp, dh) = drift(&coupled(), DVec3::new(0.2, 0.05, -0.03), DVec3::new(0.4, -1.0, 0.6), 1e-3, 20_000);
        assert!(de < 1e-11 && dp < 1e-11 && dh < 1e-11, "energy {de:e}, impulse {dp:e}, angular impulse {dh:e}");
    }

    #[test]
    fn the_munk_moment_turns_a_slender_body_broadside() {
        // Moving along its length, slightly off, the ellipsoid turns further off (the surge
        // added mass, 0.0114 kg here, is far below the sway one, 0.19 kg).
        let m = ellipsoid();
        let (mut p, mut l) = m.impulse(DVec3::new(0.1, 0.002, 0.0), DVec3::ZERO);
        let mut r = DQuat::IDENTITY;
        for _ in 0..2000 {
            let step = midpoint_step(&m, p, l, 1e-3).expect("a step");
            r = (r * step.turn).normalize();
            (p, l) = step.impulse;
        }
        let heading = (r * DVec3::X).y.atan2((r * DVec3::X).x);
        assert!(heading < -0.05, "heading {heading} rad: the body should turn from the flow toward broadside");
    }

    #[test]
    fn a_step_far_too_long_is_refused() {
        assert_eq!(midpoint_step(&ellipsoid(), DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 0.3), 50.0), None);
    }
}
