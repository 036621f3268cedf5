//! Link geometry: volume, solid inertia, projected areas and the enclosing ellipsoid.
//!
//! Every shape is centred on the link's reference point (its centre of mass) with its long axis,
//! where it has one, along the body x axis.

use glam::DVec3;
use std::f64::consts::PI;

/// The geometry of a link, in its body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// Sphere of radius `radius`, m.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// Ellipsoid with semi-axes along body x, y, z, m.
    Ellipsoid {
        /// Semi-axes (r_x, r_y, r_z), m.
        semi_axes: DVec3,
    },
    /// Box with half-extents along body x, y, z, m.
    Box {
        /// Half-extents, m.
        half_extents: DVec3,
    },
    /// Solid circular cylinder along body x.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length along x, m.
        length: f64,
    },
    /// Capsule along body x: a cylinder with hemispherical ends.
    Capsule {
        /// Radius, m.
        radius: f64,
        /// Total length along x, end caps included, m (at least `2 radius`).
        length: f64,
    },
    /// Flat plate (a fin): chord along body x, thickness along y (its normal), span along z.
    Plate {
        /// Chord along x, m.
        chord: f64,
        /// Span along z, m.
        span: f64,
        /// Thickness along y, m.
        thickness: f64,
    },
}

impl Shape {
    /// Volume, m^3.
    #[must_use]
    pub fn volume(&self) -> f64 {
        match *self {
            Shape::Sphere { radius } => 4.0 / 3.0 * PI * radius.powi(3),
            Shape::Ellipsoid { semi_axes: r } => 4.0 / 3.0 * PI * r.x * r.y * r.z,
            Shape::Box { half_extents: h } => 8.0 * h.x * h.y * h.z,
            Shape::Cylinder { radius, length } => PI * radius * radius * length,
            Shape::Capsule { radius, length } => {
                PI * radius * radius * (length - 2.0 * radius) + 4.0 / 3.0 * PI * radius.powi(3)
            }
            Shape::Plate { chord, span, thickness } => chord * span * thickness,
        }
    }

    /// Principal moments of inertia (about body x, y, z through the centre) of the solid shape of
    /// uniform density with total mass `mass`, kg m^2.
    #[must_use]
    pub fn solid_inertia(&self, mass: f64) -> DVec3 {
        match *self {
            Shape::Sphere { radius } => DVec3::splat(0.4 * mass * radius * radius),
            Shape::Ellipsoid { semi_axes: r } => {
                let r2 = r * r;
                mass / 5.0 * DVec3::new(r2.y + r2.z, r2.x + r2.z, r2.x + r2.y)
            }
            Shape::Box { half_extents: h } => {
                let h2 = h * h;
                mass / 3.0 * DVec3::new(h2.y + h2.z, h2.x + h2.z, h2.x + h2.y)
            }
            Shape::Cylinder { radius, length } => {
                let transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
                DVec3::new(0.5 * mass * radius * radius, transverse, transverse)
            }
            Shape::Capsule { radius: r, length } => {
                // Cylinder of length h plus two hemispheres, each hemisphere's centre of mass
                // 3r/8 from its flat face: I_t = m_c (3r^2 + h^2)/12 + m_s (2r^2/5 + h^2/4 + 3hr/8).
                let h = length - 2.0 * r;
                let (v_c, v_s) = (PI * r * r * h, 4.0 / 3.0 * PI * r.powi(3));
                let (m_c, m_s) = (mass * v_c / (v_c + v_s), mass * v_s / (v_c + v_s));
                let axial = 0.5 * m_c * r * r + 0.4 * m_s * r * r;
                let transverse =
                    m_c * (3.0 * r * r + h * h) / 12.0 + m_s * (0.4 * r * r + h * h / 4.0 + 3.0 * h * r / 8.0);
                DVec3::new(axial, transverse, transverse)
            }
            Shape::Plate { chord, span, thickness } => {
                Shape::Box { half_extents: DVec3::new(chord, thickness, span) * 0.5 }.solid_inertia(mass)
            }
        }
    }

    /// Area projected on the plane normal to each body axis (the frontal area for motion along
    /// that axis), m^2.
    #[must_use]
    pub fn projected_areas(&self) -> DVec3 {
        match *self {
            Shape::Sphere { radius } => DVec3::splat(PI * radius * radius),
            Shape::Ellipsoid { semi_axes: r } => PI * DVec3::new(r.y * r.z, r.x * r.z, r.x * r.y),
            Shape::Box { half_extents: h } => 4.0 * DVec3::new(h.y * h.z, h.x * h.z, h.x * h.y),
            Shape::Cylinder { radius, length } => {
                DVec3::new(PI * radius * radius, 2.0 * radius * length, 2.0 * radius * length)
            }
            Shape::Capsule { radius, length } => {
                let side = 2.0 * radius * (length - 2.0 * radius) + PI * radius * radius;
                DVec3::new(PI * radius * radius, side, side)
            }
            Shape::Plate { chord, span, thickness } => DVec3::new(thickness * span, chord * span, chord * thickness),
        }
    }

    /// Semi-axes of the ellipsoid whose semi-axes are the shape's half-extents (MuJoCo's rule for
    /// the fluid model of boxes and capsules), m.
    #[must_use]
    pub fn enclosing_ellipsoid(&self) -> DVec3 {
        self.half_extents()
    }

    /// Half-extents of the shape's bounding box along body x, y, z, m.
    #[must_use]
    pub fn half_extents(&self) -> DVec3 {
        match *self {
            Shape::Sphere { radius } => DVec3::splat(radius),
            Shape::Ellipsoid { semi_axes } => semi_axes,
            Shape::Box { half_extents } => half_extents,
            Shape::Cylinder { radius, length } | Shape::Capsule { radius, length } => {
                DVec3::new(0.5 * length, radius, radius)
            }
            Shape::Plate { chord, span, thickness } => DVec3::new(chord, thickness, span) * 0.5,
        }
    }

    /// How far the shape reaches from its centre along the unit direction `d` (body frame): its
    /// support function, `max p . d` over its points, m.
    #[must_use]
    pub fn reach(&self, d: DVec3) -> f64 {
        match *self {
            Shape::Sphere { radius } => radius,
            Shape::Ellipsoid { semi_axes } => (semi_axes * d).length(),
            Shape::Cylinder { radius, length } => 0.5 * length * d.x.abs() + radius * d.y.hypot(d.z),
            Shape::Capsule { radius, length } => (0.5 * length - radius) * d.x.abs() + radius,
            Shape::Box { .. } | Shape::Plate { .. } => self.half_extents().dot(d.abs()),
        }
    }

    /// Length along body x, m.
    #[must_use]
    pub fn length(&self) -> f64 {
        2.0 * self.half_extents().x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shape_reaches_its_support_along_a_direction() {
        // Capsule 0.2 m long, r = 0.02: its tip along x, its side across.
        let capsule = Shape::Capsule { radius: 0.02, length: 0.2 };
        assert!((capsule.reach(DVec3::X) - 0.1).abs() < 1e-15 && (capsule.reach(DVec3::NEG_Z) - 0.02).abs() < 1e-15);
        // Ellipsoid (0.3, 0.4, 0.1) along (1, 1, 0)/sqrt 2: sqrt((0.09 + 0.16) / 2) = 0.3535534.
        let d = DVec3::new(1.0, 1.0, 0.0).normalize();
        assert!((Shape::Ellipsoid { semi_axes: DVec3::new(0.3, 0.4, 0.1) }.reach(d) - 0.353_553_4).abs() < 1e-7);
        // Box (0.1, 0.2, 0.3) along the same: (0.1 + 0.2) / sqrt 2 = 0.2121320.
        assert!((Shape::Box { half_extents: DVec3::new(0.1, 0.2, 0.3) }.reach(d) - 0.212_132_0).abs() < 1e-7);
    }

    #[test]
    fn volumes_by_hand() {
        assert!((Shape::Sphere { radius: 0.05 }.volume() - 5.235_988e-4).abs() < 1e-9);
        assert!((Shape::Cylinder { radius: 0.05, length: 0.5 }.volume() - 3.926_991e-3).abs() < 1e-9);
        // A capsule of length 2r is a sphere.
        let capsule = Shape::Capsule { radius: 0.05, length: 0.1 };
        assert!((capsule.volume() - Shape::Sphere { radius: 0.05 }.volume()).abs() < 1e-15);
        assert!((Shape::Plate { chord: 0.1, span: 0.2, thickness: 0.002 }.volume() - 4e-5).abs() < 1e-15);
    }

    #[test]
    fn a_short_capsule_has_the_inertia_of_a_sphere() {
        let capsule = Shape::Capsule { radius: 0.05, length: 0.1 }.solid_inertia(2.0);
        let sphere = Shape::Sphere { radius: 0.05 }.solid_inertia(2.0);
        assert!((capsule - sphere).length() < 1e-15);
    }

    #[test]
    fn cylinder_inertia_by_hand() {
        // m = 3.927, r = 0.05, L = 0.5: I_x = m r^2 / 2 = 0.00490875.
        let i = Shape::Cylinder { radius: 0.05, length: 0.5 }.solid_inertia(3.927);
        assert!((i.x - 0.004_908_75).abs() < 1e-12);
        assert!((i.y - 3.927 * (3.0 * 0.0025 + 0.25) / 12.0).abs() < 1e-12);
    }
}
