//! The seam of the added mass that is not a force on a link: the part of a link's added-mass
//! matrices that rapier's mass properties cannot carry changes the joint-space mass matrix, so it
//! is applied around rapier's step, by one interface: registered once per robot, prepared before
//! the step (from the start-of-step state), corrected after it (the end-of-step velocities), and
//! what it applied recorded on each link's `added_mass` entry.
//!
//! [`ImplicitAddedMass`](super::ImplicitAddedMass) is the engine's: the anisotropic rest and the
//! force-moment coupling implicit in impulse form, a free body by the implicit midpoint rule
//! (`docs/physics.md` 2.8 and 2.10). Where the rest of the added mass lives: the matrices (the
//! quadrature of strips, the ellipsoid factors, the strip coupling) are pure functions in
//! `nekton_hydro::added_mass` and `nekton_hydro::reactive`; the explicit part (the Munk moment, the
//! acceleration form's difference, the whole force on a prescribed link) is the force model's,
//! `forces/models/added_mass.rs`; the isotropic part is in the bodies' mass properties
//! (`bodies.rs`). Another treatment (a panel method's full 6x6 matrix read from a file, or one
//! that leaves the rest out) is another implementation of this trait, given to the partitions in
//! place of the engine's.

use bevy_ecs::prelude::Entity;
use glam::DVec3;
use nekton_hydro::AddedMassMatrices;
use rapier3d::prelude::{PhysicsWorld, RigidBodyHandle};

/// A link handed to the seam when its robot is built: its body, its entity, its added mass (the
/// whole matrices; the seam keeps what it needs of them) and what a deploying fin adds to them at
/// full deployment (zero for a link that does not deploy).
pub(crate) type AddedMassLink = (RigidBodyHandle, Entity, AddedMassMatrices, AddedMassMatrices);

/// The added mass applied around rapier's step, in one partition's world.
pub(crate) trait JointSpaceAddedMass: Send + Sync + std::fmt::Debug {
    /// Takes a robot's links (`root` its root body); returns the bodies and entities it keeps,
    /// the links whose added mass it applies (a one-link robot among them is stepped whole).
    fn register(&mut self, root: RigidBodyHandle, links: Vec<AddedMassLink>) -> Vec<(RigidBodyHandle, Entity)>;

    /// The deployment factors of this step, at its start and end, of every link with a
    /// deploying fin.
    fn set_deployment(&mut self, factors: &dyn Fn(Entity) -> Option<(f64, f64)>);

    /// Before rapier's step: reads the start-of-step state (velocities relative to `current`).
    fn prepare(&mut self, world: &mut PhysicsWorld, dt: f64, current: DVec3);

    /// After rapier's step: corrects the end-of-step velocities.
    fn correct(&mut self, world: &mut PhysicsWorld, dt: f64);

    /// The force and torque applied on each link this step, world frame, N and N m.
    fn applied(&self) -> &[(Entity, DVec3, DVec3)];

    /// The first link whose correction could not be made this step (the run stops on it).
    fn singular(&self) -> Option<Entity>;
}
