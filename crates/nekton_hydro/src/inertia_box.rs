//! MuJoCo's inertia-box fluid model (`docs/physics.md` section 6.1): the fluid force MuJoCo puts
//! on every body of a model whose `<option>` sets a density or a viscosity and none of whose geoms
//! asks for the ellipsoid model (Gymnasium's Swimmer is such a model).
//!
//! Symbols follow MuJoCo's code (`engine_passive.c`, `mj_inertiaBoxFluidModel`): a body of mass
//! `m` and principal moments `I = (I0, I1, I2)` is replaced by the box of uniform density with
//! the same mass and moments, of sides
//!
//! ```text
//! b_i = sqrt(6 max(1e-15, I_j + I_k - I_i) / m)          ((i, j, k) cyclic)
//! ```
//!
//! and with `v`, `w` the velocity of the body's centre of mass relative to the fluid and its
//! angular velocity, on the principal axes, `rho` and `mu` the fluid's density and dynamic
//! viscosity, `D = (b0 + b1 + b2) / 3` the diameter of the equivalent sphere:
//!
//! ```text
//! F_i = -3 pi D mu v_i  -  1/2 rho b_j b_k |v_i| v_i
//! T_i = -pi D^3 mu w_i  -  rho b_i (b_j^4 + b_k^4) |w_i| w_i / 64
//! ```
//!
//! The quadratic force is a drag coefficient of 1 on each face; the quadratic torque that of a
//! plate of the face's size spinning about its own axis. No lift, no added mass.

use crate::kinematics::BodyVelocity;
use crate::wrench::Wrench;
use glam::DVec3;
use std::f64::consts::PI;

/// MuJoCo's `mjMINVAL`: the floor under `I_j + I_k - I_i` before its square root.
const MIN_VALUE: f64 = 1e-15;

/// The equivalent box of a body, with what its wrench takes of it, worked out once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertiaBox {
    /// Sides `b` of the box, principal axes, m.
    sides: DVec3,
    /// The equivalent sphere's diameter `D`, m.
    diameter: f64,
    /// Each face's area across each axis, `b_j b_k`, m^2.
    faces: DVec3,
    /// Each axis's plate factor `b_i (b_j^4 + b_k^4) / 64`, m^5.
    plates: DVec3,
}

impl InertiaBox {
    /// The box of a body of mass `mass` (kg, > 0) and principal moments `inertia` (kg m^2).
    #[must_use]
    pub fn from_inertia(mass: f64, inertia: DVec3) -> Self {
        let side = |i: f64, j: f64, k: f64| (MIN_VALUE.max(j + k - i) / mass * 6.0).sqrt();
        Self::from_sides(DVec3::new(
            side(inertia.x, inertia.y, inertia.z),
            side(inertia.y, inertia.z, inertia.x),
            side(inertia.z, inertia.x, inertia.y),
        ))
    }

    /// The box of sides `b` (m).
    fn from_sides(b: DVec3) -> Self {
        let b4 = b * b * b * b;
        Self {
            sides: b,
            diameter: b.element_sum() / 3.0,
            faces: DVec3::new(b.y * b.z, b.z * b.x, b.x * b.y),
            plates: b * DVec3::new(b4.y + b4.z, b4.z + b4.x, b4.x + b4.y) / 64.0,
        }
    }

    /// The box's sides, m.
    #[must_use]
    pub fn sides(&self) -> DVec3 {
        self.sides
    }

    /// The wrench on the body, principal axes, about its centre of mass, for velocities `v`
    /// relative to a fluid of density `density` (kg/m^3) and dynamic viscosity `viscosity` (Pa s).
    #[must_use]
    pub fn wrench(&self, density: f64, viscosity: f64, v: &BodyVelocity) -> Wrench {
        let (diameter, faces, plates) = (self.diameter, self.faces, self.plates);
        let force = -3.0 * PI * diameter * viscosity * v.linear - 0.5 * density * faces * v.linear.abs() * v.linear;
        let torque = -PI * diameter.powi(3) * viscosity * v.angular - density * plates * v.angular.abs() * v.angular;
        Wrench::new(force, torque)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_box_of_a_solid_box_is_the_box() {
        // A solid box of sides (a, b, c) and mass m has I_x = m (b^2 + c^2) / 12, so
        // I_y + I_z - I_x = m a^2 / 6 and the formula gives back a.
        let (m, a, b, c) = (3.0, 1.0, 0.5, 0.2);
        let inertia = m / 12.0 * DVec3::new(b * b + c * c, a * a + c * c, a * a + b * b);
        let sides = InertiaBox::from_inertia(m, inertia).sides();
        assert!((sides - DVec3::new(a, b, c)).abs().max_element() < 1e-15, "{sides}");
    }

    #[test]
    fn a_flat_moment_set_floors_at_mujocos_minimum() {
        // I_y + I_z - I_x = 0: the side is sqrt(6e-15 / m).
        let sides = InertiaBox::from_inertia(6.0, DVec3::new(2.0, 1.0, 1.0)).sides();
        assert_eq!(sides.x, 1e-15f64.sqrt());
    }

    #[test]
    fn wrench_by_hand() {
        // Sides (1, 0.5, 0.2), rho = 1000, mu = 0.1, v = (2, -1, 0.5), w = (0.3, 0, -1).
        // D = 1.7 / 3 = 0.5666667; viscous 3 pi D mu = 0.5340708 N s/m, pi D^3 mu = 0.05716535.
        // Quadratic force 1/2 rho (0.1, 0.2, 0.5) |v| v = (200, -100, 62.5) against v.
        // Quadratic torque rho b_i (b_j^4 + b_k^4) / 64 = (1.0015625, 7.825, 3.3203125) x |w| w.
        // F = (-1.0681415 - 200, 0.5340708 + 100, -0.2670354 - 62.5)
        // T = (-0.0171496 - 0.0901406, 0, 0.0571654 + 3.3203125)
        let v = BodyVelocity { linear: DVec3::new(2.0, -1.0, 0.5), angular: DVec3::new(0.3, 0.0, -1.0) };
        let model = InertiaBox::from_sides(DVec3::new(1.0, 0.5, 0.2));
        let w = model.wrench(1000.0, 0.1, &v);
        let expected =
            Wrench::new(DVec3::new(-201.0681415, 100.5340708, -62.7670354), DVec3::new(-0.1072902, 0.0, 3.3774779));
        assert!((w.force - expected.force).abs().max_element() < 1e-6, "{w:?}");
        assert!((w.torque - expected.torque).abs().max_element() < 1e-6, "{w:?}");
    }
}
