//! A MuJoCo-compatible ellipsoid fluid model (`docs/physics.md` section 6), for users who bring
//! `fluidcoef` values from MuJoCo.
//!
//! Symbols follow MuJoCo's code (`engine_passive.c`, `mj_viscousForces` and
//! `mj_addedMassForces`), in its own units: semi-axes `r = (r0, r1, r2)` of the geom's ellipsoid
//! (body frame), `d_max >= d_mid >= d_min` their sorted values, `V = 4/3 pi r0 r1 r2`, fluid
//! density `rho`, dynamic viscosity `mu`, body-frame velocity `v` and angular velocity `w`
//! relative to the fluid, coefficients `(C_blunt, C_slender, C_ang, C_K, C_M)` with MuJoCo's
//! defaults `(0.5, 0.25, 1.5, 1.0, 1.0)`. Terms:
//! - Magnus lift `C_M rho V (w x v)`;
//! - Kutta lift `C_K rho A_proj cos_a (n x v) x v`, `n_i = (r_j r_k)^2 v_i`, with
//!   `A_proj = pi sqrt(sum (r_j r_k)^4 v_i^2 / sum (r_j r_k v_i)^2)` the area projected along `v`
//!   and `cos_a = sum (r_j r_k v_i)^2 / (|v| sum (r_j r_k)^4 v_i^2)`;
//! - quadratic drag `-rho |v| (C_blunt A_proj + C_slender (A_max - A_proj)) v`,
//!   `A_max = pi d_max d_mid` (the code's; its documentation writes `4 pi r_max r_min`);
//! - linear (Stokes) drag `-3 pi D mu v`, `D = 2/3 (r0 + r1 + r2)`, with `mu` the dynamic
//!   viscosity whatever MuJoCo's documentation calls it;
//! - angular drag `-(pi D^3 mu + rho |m|) w`, `m_i = w_i (C_ang I_i + C_slender (I_max - I_i))`,
//!   `I_i = 8/15 pi r_i max(r_j, r_k)^4`, `I_max = 8/15 pi d_mid d_max^4` (the slender coefficient
//!   enters here too, so the angular drag is not additive over the coefficients);
//! - the added-mass velocity terms, acting whenever `rho > 0` even with every coefficient zero:
//!   force `p x w`, torque `p x v + L x w`, `p = rho m_A v`, `L = rho I_A w`, with the virtual mass
//!   and inertia of the ellipsoid (the same kappa integrals as [`crate::added_mass::ellipsoid`]).
//!   MuJoCo never applies the acceleration part of added mass; neither does this model.
//!
//! Where MuJoCo's code divides by `max(mjMINVAL, ...)` in `A_proj` and `cos_a`, this model works
//! with the unit direction `v / |v|`, so that the Kutta lift and the blunt and slender drag scale
//! exactly with `|v|^2` down to small speeds (an older MuJoCo clamps both denominators, which
//! shrinks a thin plate's Kutta force several times at low speed; MuJoCo 4.0.1 scales exactly).

use crate::added_mass;
use crate::kinematics::BodyVelocity;
use crate::wrench::Wrench;
use glam::DVec3;
use std::f64::consts::PI;

/// The five coefficients and the ellipsoid of a geom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EllipsoidFluid {
    /// Semi-axes, body frame, m (set with [`EllipsoidFluid::with_defaults`], which also works out
    /// the virtual mass: change them through it).
    semi_axes: DVec3,
    /// Virtual mass and inertia per unit density (the kappa integrals, once).
    virtual_mass: added_mass::AddedMassMatrices,
    /// Blunt drag coefficient.
    pub blunt: f64,
    /// Slender drag coefficient.
    pub slender: f64,
    /// Angular drag coefficient.
    pub angular: f64,
    /// Kutta lift coefficient.
    pub kutta: f64,
    /// Magnus lift coefficient.
    pub magnus: f64,
}

/// A moving body's speed, direction and projected cross-section ([`EllipsoidFluid::projection`]).
struct Moving {
    speed: f64,
    direction: DVec3,
    area: f64,
    scaled_normal: DVec3,
}

impl EllipsoidFluid {
    /// MuJoCo's default coefficients `(0.5, 0.25, 1.5, 1.0, 1.0)` on these semi-axes.
    #[must_use]
    pub fn with_defaults(semi_axes: DVec3) -> Self {
        Self {
            semi_axes,
            virtual_mass: added_mass::ellipsoid(1.0, semi_axes),
            blunt: 0.5,
            slender: 0.25,
            angular: 1.5,
            kutta: 1.0,
            magnus: 1.0,
        }
    }

    /// The semi-axes, m.
    #[must_use]
    pub fn semi_axes(&self) -> DVec3 {
        self.semi_axes
    }

    fn sorted(&self) -> (f64, f64, f64) {
        let r = self.semi_axes;
        let (d_max, d_min) = (r.max_element(), r.min_element());
        (d_max, r.x + r.y + r.z - d_max - d_min, d_min)
    }

    /// Volume `4/3 pi r0 r1 r2`, m^3.
    #[must_use]
    pub fn volume(&self) -> f64 {
        4.0 / 3.0 * PI * self.semi_axes.x * self.semi_axes.y * self.semi_axes.z
    }

    /// `(A_proj, cos_a n)` for the unit direction `u`: the projected area and the (unit-scaled)
    /// normal of the projected cross-section.
    /// The fourth powers are squares of squares, not `powf(4.0)` (a libm call, 2.6 % of a step of
    /// 100 chains on this model; the two differ in the last bits).
    fn projection(&self, u: DVec3) -> (f64, DVec3) {
        let r = self.semi_axes;
        let pair = DVec3::new(r.y * r.z, r.z * r.x, r.x * r.y);
        let squared = pair * pair;
        let denominator = (squared * squared * u * u).element_sum();
        let numerator = (squared * u * u).element_sum();
        let area = PI * (denominator / numerator).sqrt();
        let normal = squared * u;
        (area, normal * (numerator / denominator))
    }

    /// The speed `|v|`, the unit direction of `v` and its projection, once for the Kutta lift and
    /// the quadratic drag; `None` at rest.
    fn moving(&self, v: &BodyVelocity) -> Option<Moving> {
        let speed = v.linear.length();
        if speed == 0.0 {
            return None;
        }
        let direction = v.linear / speed;
        let (area, scaled_normal) = self.projection(direction);
        Some(Moving { speed, direction, area, scaled_normal })
    }

    fn kutta(&self, density: f64, m: &Moving) -> DVec3 {
        let circulation = self.kutta * density * m.area * m.scaled_normal.cross(m.direction);
        m.speed * m.speed * circulation.cross(m.direction)
    }

    fn drag(&self, density: f64, v: &BodyVelocity, m: &Moving) -> DVec3 {
        let (d_max, d_mid, _) = self.sorted();
        let a_max = PI * d_max * d_mid;
        -density * m.speed * (self.blunt * m.area + self.slender * (a_max - m.area)) * v.linear
    }

    /// Magnus lift `C_M rho V (w x v)`, N.
    #[must_use]
    pub fn magnus_force(&self, density: f64, v: &BodyVelocity) -> DVec3 {
        self.magnus * density * self.volume() * v.angular.cross(v.linear)
    }

    /// Kutta lift `C_K rho A_proj cos_a (n x v) x v`, N (zero at rest).
    #[must_use]
    pub fn kutta_force(&self, density: f64, v: &BodyVelocity) -> DVec3 {
        self.moving(v).map_or(DVec3::ZERO, |m| self.kutta(density, &m))
    }

    /// Quadratic drag `-rho |v| (C_blunt A_proj + C_slender (A_max - A_proj)) v`, N.
    #[must_use]
    pub fn quadratic_drag(&self, density: f64, v: &BodyVelocity) -> DVec3 {
        self.moving(v).map_or(DVec3::ZERO, |m| self.drag(density, v, &m))
    }

    /// Equivalent sphere diameter `D = 2/3 (r0 + r1 + r2)`, m.
    fn sphere_diameter(&self) -> f64 {
        2.0 / 3.0 * self.semi_axes.element_sum()
    }

    /// Stokes drag `-3 pi D mu v` and torque `-pi D^3 mu w`.
    #[must_use]
    pub fn viscous(&self, viscosity: f64, v: &BodyVelocity) -> Wrench {
        let d = self.sphere_diameter();
        Wrench::new(-3.0 * PI * d * viscosity * v.linear, -PI * d * d * d * viscosity * v.angular)
    }

    /// Quadratic angular drag `-rho |m| w`, N m.
    #[must_use]
    pub fn angular_drag(&self, density: f64, v: &BodyVelocity) -> DVec3 {
        let r = self.semi_axes;
        let (d_max, d_mid, _) = self.sorted();
        let moment = |i: usize| {
            let (a, b, c) = (r[i], r[(i + 1) % 3], r[(i + 2) % 3]);
            8.0 / 15.0 * PI * a * b.max(c).powi(4)
        };
        let i_max = 8.0 / 15.0 * PI * d_mid * d_max.powi(4);
        let w = v.angular;
        let m = DVec3::new(
            w.x * (self.angular * moment(0) + self.slender * (i_max - moment(0))),
            w.y * (self.angular * moment(1) + self.slender * (i_max - moment(1))),
            w.z * (self.angular * moment(2) + self.slender * (i_max - moment(2))),
        );
        -density * m.length() * w
    }

    /// The added-mass velocity terms: force `p x w`, torque `p x v + L x w`.
    #[must_use]
    pub fn added_mass_terms(&self, density: f64, v: &BodyVelocity) -> Wrench {
        let p = density * self.virtual_mass.translational * v.linear;
        let l = density * self.virtual_mass.rotational * v.angular;
        Wrench::new(p.cross(v.angular), p.cross(v.linear) + l.cross(v.angular))
    }

    /// The whole model's wrench about the geom's centre, body frame.
    #[must_use]
    pub fn wrench(&self, density: f64, viscosity: f64, v: &BodyVelocity) -> Wrench {
        let mut w = self.added_mass_terms(density, v) + self.viscous(viscosity, v);
        let (kutta, drag) = match self.moving(v) {
            Some(m) => (self.kutta(density, &m), self.drag(density, v, &m)),
            None => (DVec3::ZERO, DVec3::ZERO),
        };
        w.force += self.magnus_force(density, v) + kutta + drag;
        w.torque += self.angular_drag(density, v);
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moving(linear: DVec3, angular: DVec3) -> BodyVelocity {
        BodyVelocity { linear, angular }
    }

    fn sphere() -> EllipsoidFluid {
        EllipsoidFluid::with_defaults(DVec3::splat(0.1))
    }

    #[test]
    fn sphere_quadratic_drag_by_hand() {
        // A_proj = A_max = pi r^2: F = rho |v| C_blunt pi r^2 v = 1000 * 0.5 * pi * 0.01 = 15.70796 N.
        let f = sphere().quadratic_drag(1000.0, &moving(DVec3::X, DVec3::ZERO));
        assert!((f.x + 15.707_963).abs() < 1e-5 && f.y == 0.0 && f.z == 0.0);
        // It scales with |v|^2, however slow.
        let slow = sphere().quadratic_drag(1000.0, &moving(DVec3::X * 1e-6, DVec3::ZERO));
        assert!((slow.x / f.x - 1e-12).abs() < 1e-20);
    }

    #[test]
    fn magnus_force_by_hand() {
        // C_M rho V (w x v), V = 4/3 pi 0.001 = 4.18879e-3: z x x = y -> (0, 4.18879, 0) N.
        let f = sphere().magnus_force(1000.0, &moving(DVec3::X, DVec3::Z));
        assert!((f - DVec3::new(0.0, 4.188_790, 0.0)).length() < 1e-5);
    }

    #[test]
    fn a_sphere_has_no_kutta_lift_and_a_tilted_disc_has() {
        assert!(sphere().kutta_force(1000.0, &moving(DVec3::new(0.3, 0.4, 0.5), DVec3::ZERO)).length() < 1e-12);
        // Disc (0.1, 0.1, 0.001) moving at 30 deg below its plane: worked by hand from the
        // formulas above, F = (6.802087, 0, 11.781561) N at 1 m/s, four times that at 2 m/s.
        let disc = EllipsoidFluid::with_defaults(DVec3::new(0.1, 0.1, 0.001));
        let a = 30f64.to_radians();
        let f1 = disc.kutta_force(1000.0, &moving(DVec3::new(a.cos(), 0.0, -a.sin()), DVec3::ZERO));
        assert!((f1 - DVec3::new(6.802_087, 0.0, 11.781_561)).length() < 1e-5, "{f1}");
        let f2 = disc.kutta_force(1000.0, &moving(DVec3::new(2.0 * a.cos(), 0.0, -2.0 * a.sin()), DVec3::ZERO));
        assert!((f2 - 4.0 * f1).length() < 1e-9);
    }

    #[test]
    fn viscous_terms_are_stokes_for_a_sphere() {
        // D = 2r: -3 pi D mu v = -6 pi r mu v; -pi D^3 mu w = -8 pi r^3 mu w.
        let w = sphere().viscous(1e-3, &moving(DVec3::X, DVec3::Z));
        assert!((w.force.x + 6.0 * PI * 0.1 * 1e-3).abs() < 1e-15);
        assert!((w.torque.z + 8.0 * PI * 1e-3 * 1e-3).abs() < 1e-15);
    }

    #[test]
    fn angular_drag_by_hand_and_not_additive() {
        // Sphere: I_i = I_max = 8/15 pi r^5 = 1.675516e-5; m_z = 1.5 I: torque -1000 * 2.513274e-5.
        let t = sphere().angular_drag(1000.0, &moving(DVec3::ZERO, DVec3::Z));
        assert!((t.z + 0.025_132_74).abs() < 1e-8);
        // An elongated body rolling about its long axis: the slender coefficient enters,
        // m_x = w (C_ang I_x + C_slender (I_max - I_x)), I_x = 8/15 pi 0.3 0.05^4 = 3.1416e-6,
        // I_max = 8/15 pi 0.05 0.3^4 = 6.7858e-4: torque -1000 (1.5 I_x + 0.25 (I_max - I_x)).
        let rod = EllipsoidFluid::with_defaults(DVec3::new(0.3, 0.05, 0.05));
        let roll = moving(DVec3::ZERO, DVec3::X);
        let (i_x, i_max) = (8.0 / 15.0 * PI * 0.3 * 0.05f64.powi(4), 8.0 / 15.0 * PI * 0.05 * 0.3f64.powi(4));
        let expected = -1000.0 * (1.5 * i_x + 0.25 * (i_max - i_x));
        assert!((rod.angular_drag(1000.0, &roll).x - expected).abs() < 1e-12);
        let without = EllipsoidFluid { slender: 0.0, ..rod };
        assert!((without.angular_drag(1000.0, &roll).x + 1000.0 * 1.5 * i_x).abs() < 1e-12);
    }

    #[test]
    fn added_mass_terms_act_with_every_coefficient_zero() {
        // Sphere: virtual mass V/2, p = rho V/2 v = 2.094395 (1,0,0); force p x w = (0, -2.094395, 0).
        let zero = EllipsoidFluid { blunt: 0.0, slender: 0.0, angular: 0.0, kutta: 0.0, magnus: 0.0, ..sphere() };
        let w = zero.wrench(1000.0, 0.0, &moving(DVec3::X, DVec3::Z));
        assert!((w.force - DVec3::new(0.0, -2.094_395, 0.0)).length() < 1e-5, "{:?}", w.force);
    }
}
