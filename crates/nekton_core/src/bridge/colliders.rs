//! Contact geometry: a collider per link from its shape, and the pool's floor and walls.
//!
//! parry has no ellipsoid: an ellipsoid's collider is the convex hull of 98 points on its surface
//! (a latitude-longitude grid), which lies inside it and is at most 3 % short of it between the
//! grid points. Cylinders are rotated onto the body x axis. Link colliders carry no mass (the
//! link's mass properties are ours) and the links of one robot do not collide with each other.

use glam::{DVec3, Vec3};
use nekton_hydro::Shape;
use rapier3d::prelude::{ColliderBuilder, PhysicsWorld, Pose, RigidBodyHandle};

/// Friction of every contact: wet plastic and painted surfaces (0.2-0.4).
pub const FRICTION: f32 = 0.3;

/// `user_data` of the floor's collider.
pub(crate) const FLOOR: u128 = u128::MAX;
/// `user_data` of a wall's collider.
pub(crate) const WALL: u128 = u128::MAX - 1;

/// Thickness of the pool's floor and walls, m.
const WALL_THICKNESS: f64 = 0.1;

/// The pool: a floor at z = 0 and four walls around `x in [-L/2, L/2]`, `y in [-W/2, W/2]`, up to
/// the depth, whose centre of the floor is the world origin. Also a resource of the world, so that
/// recorders can draw it.
#[derive(bevy_ecs::prelude::Resource, Clone, Copy, Debug, PartialEq)]
pub struct PoolSpec {
    /// Inner length (x), width (y) and depth (z), m.
    pub size: DVec3,
    /// Whether to build the four walls (the floor is always built).
    pub walls: bool,
    /// Whether to close the pool with a rigid lid at the water's surface: the free surface is out
    /// of scope, and a lid keeps a climbing robot in the water (the rigid-lid approximation).
    pub lid: bool,
}

impl PoolSpec {
    /// Whether a point lies inside the pool's water volume.
    #[must_use]
    pub fn contains(&self, point: DVec3) -> bool {
        point.x.abs() <= self.size.x / 2.0
            && point.y.abs() <= self.size.y / 2.0
            && point.z >= 0.0
            && point.z <= self.size.z
    }

    /// The boxes of the floor (first), the walls and the lid, each as (half extents, centre), m,
    /// world frame, `WALL_THICKNESS` thick outside the water volume.
    #[must_use]
    pub fn boxes(&self) -> Vec<(DVec3, DVec3)> {
        let t = WALL_THICKNESS;
        let (l, w, d) = (self.size.x, self.size.y, self.size.z);
        let mut boxes = vec![(DVec3::new(l / 2.0 + t, w / 2.0 + t, t / 2.0), DVec3::new(0.0, 0.0, -t / 2.0))];
        if self.walls {
            let x_wall = DVec3::new(t / 2.0, w / 2.0 + t, d / 2.0);
            let y_wall = DVec3::new(l / 2.0 + t, t / 2.0, d / 2.0);
            boxes.push((x_wall, DVec3::new(l / 2.0 + t / 2.0, 0.0, d / 2.0)));
            boxes.push((x_wall, DVec3::new(-l / 2.0 - t / 2.0, 0.0, d / 2.0)));
            boxes.push((y_wall, DVec3::new(0.0, w / 2.0 + t / 2.0, d / 2.0)));
            boxes.push((y_wall, DVec3::new(0.0, -w / 2.0 - t / 2.0, d / 2.0)));
        }
        if self.lid {
            boxes.push((DVec3::new(l / 2.0 + t, w / 2.0 + t, t / 2.0), DVec3::new(0.0, 0.0, d + t / 2.0)));
        }
        boxes
    }
}

fn ellipsoid_points(r: DVec3) -> Vec<Vec3> {
    let mut points = vec![Vec3::new(0.0, 0.0, r.z as f32), Vec3::new(0.0, 0.0, -r.z as f32)];
    for i in 1..8 {
        let polar = std::f64::consts::PI * i as f64 / 8.0;
        for j in 0..12 {
            let azimuth = std::f64::consts::TAU * j as f64 / 12.0;
            let d = DVec3::new(polar.sin() * azimuth.cos(), polar.sin() * azimuth.sin(), polar.cos());
            points.push((d * r).as_vec3());
        }
    }
    points
}

/// The collider of a link of this shape (no mass).
pub(crate) fn link_collider(shape: &Shape) -> ColliderBuilder {
    let builder = match *shape {
        Shape::Sphere { radius } => ColliderBuilder::ball(radius as f32),
        Shape::Ellipsoid { semi_axes } => {
            ColliderBuilder::convex_hull(&ellipsoid_points(semi_axes)).expect("an ellipsoid's points span a volume")
        }
        Shape::Box { half_extents: h } => ColliderBuilder::cuboid(h.x as f32, h.y as f32, h.z as f32),
        Shape::Cylinder { radius, length } => ColliderBuilder::cylinder(0.5 * length as f32, radius as f32)
            .rotation(Vec3::new(0.0, 0.0, -std::f32::consts::FRAC_PI_2)),
        Shape::Capsule { radius, length } => {
            ColliderBuilder::capsule_x((0.5 * length - radius).max(0.0) as f32, radius as f32)
        }
        Shape::Plate { chord, span, thickness } => {
            ColliderBuilder::cuboid(0.5 * chord as f32, 0.5 * thickness as f32, 0.5 * span as f32)
        }
    };
    builder.density(0.0).friction(FRICTION)
}

/// How deep a link of `shape` at `pose` would start inside the deepest link collider already in
/// the world (the pool's are not counted: `spawn/in_pool.rs` checks those), with that collider's
/// user data (its link's entity); `None` if it overlaps none by more than `slack` m.
pub(crate) fn deepest_overlap(world: &PhysicsWorld, shape: &Shape, pose: Pose, slack: f64) -> Option<(u128, f64)> {
    let probe = link_collider(shape).build();
    let at = pose * *probe.position();
    world
        .colliders
        .iter()
        .filter(|(_, other)| other.user_data != FLOOR && other.user_data != WALL)
        .filter_map(|(_, other)| {
            let contact = rapier3d::parry::query::contact(&at, probe.shape(), other.position(), other.shape(), 0.0);
            let depth = -f64::from(contact.ok()??.dist);
            (depth > slack).then_some((other.user_data, depth))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// Attaches a link's collider to its body.
pub(crate) fn attach(world: &mut PhysicsWorld, body: RigidBodyHandle, shape: &Shape) {
    world.insert_collider(link_collider(shape), Some(body));
}

/// Builds the pool's floor and walls as fixed colliders.
pub(crate) fn insert_pool(world: &mut PhysicsWorld, pool: &PoolSpec) {
    for (k, (half, centre)) in pool.boxes().into_iter().enumerate() {
        let collider = ColliderBuilder::cuboid(half.x as f32, half.y as f32, half.z as f32)
            .position(Pose::from_translation(centre.as_vec3()))
            .friction(FRICTION)
            .user_data(if k == 0 { FLOOR } else { WALL });
        world.insert_collider(collider, None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ellipsoids_hull_points_lie_on_its_surface() {
        let r = DVec3::new(0.3, 0.1, 0.05);
        for p in ellipsoid_points(r) {
            let q = p.as_dvec3() / r;
            assert!((q.length() - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn the_pool_contains_its_middle_and_not_beyond_its_walls() {
        let pool = PoolSpec { size: DVec3::new(6.0, 3.0, 1.5), walls: true, lid: false };
        assert!(pool.contains(DVec3::new(0.0, 0.0, 0.7)));
        assert!(!pool.contains(DVec3::new(3.1, 0.0, 0.7)));
        assert!(!pool.contains(DVec3::new(0.0, 0.0, -0.01)));
    }
}
