//! Force and torque pairs.

use glam::DVec3;
use std::ops::{Add, AddAssign, Neg, Sub};

/// A force and a torque about a point that the context names (for link wrenches: the link's
/// centre of mass). Units: N and N m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    /// Force, N.
    pub force: DVec3,
    /// Torque about the reference point, N m.
    pub torque: DVec3,
}

impl Wrench {
    /// The zero wrench.
    pub const ZERO: Wrench = Wrench { force: DVec3::ZERO, torque: DVec3::ZERO };

    /// A wrench from its parts.
    #[must_use]
    pub const fn new(force: DVec3, torque: DVec3) -> Self {
        Self { force, torque }
    }

    /// A pure force applied at `point` (relative to the reference point): torque = point x force.
    #[must_use]
    pub fn force_at(force: DVec3, point: DVec3) -> Self {
        Self { force, torque: point.cross(force) }
    }

    /// Both parts rotated by `rotation` (for example from the body frame into the world frame).
    #[must_use]
    pub fn rotated(self, rotation: glam::DQuat) -> Self {
        Self { force: rotation * self.force, torque: rotation * self.torque }
    }

    /// The same wrench with its parts scaled by `factor`.
    #[must_use]
    pub fn scaled(self, factor: f64) -> Self {
        Self { force: self.force * factor, torque: self.torque * factor }
    }

    /// True when every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.force.is_finite() && self.torque.is_finite()
    }
}

impl Add for Wrench {
    type Output = Wrench;
    fn add(self, rhs: Wrench) -> Wrench {
        Wrench { force: self.force + rhs.force, torque: self.torque + rhs.torque }
    }
}

impl Sub for Wrench {
    type Output = Wrench;
    fn sub(self, rhs: Wrench) -> Wrench {
        Wrench { force: self.force - rhs.force, torque: self.torque - rhs.torque }
    }
}

impl Neg for Wrench {
    type Output = Wrench;
    fn neg(self) -> Wrench {
        Wrench { force: -self.force, torque: -self.torque }
    }
}

impl AddAssign for Wrench {
    fn add_assign(&mut self, rhs: Wrench) {
        self.force += rhs.force;
        self.torque += rhs.torque;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn force_at_a_point_makes_the_lever_torque() {
        let w = Wrench::force_at(DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.5, 0.0, 0.0));
        assert_eq!(w.torque, DVec3::new(0.0, 0.0, 1.0));
    }
}
