//! Pure hydrodynamics for Nekton.
//!
//! Every force model is a function of body-frame kinematics (velocity relative to the water),
//! geometry and coefficients, returning a [`Wrench`] about a stated point. Nothing here knows
//! about ECS or rapier: each function can be checked with a pencil, and the unit tests beside it
//! do exactly that. Units are SI; the body frame has x along the link (head-ward), y to the left,
//! z up (see `docs/physics.md`).
//!
//! Modules:
//! - [`wrench`]: force and torque pairs and their algebra.
//! - [`kinematics`]: velocity relative to the water, in the body frame.
//! - [`drag`]: per-axis quadratic, lumped normal/tangential, slender-link, Stokes, strips, and the
//!   implicit factor for stiff drag on light links.
//! - [`added_mass`]: sphere, prolate spheroid (Lamb), general ellipsoid (quadrature), flat plate
//!   and long cylinder by strip theory, and the Kirchhoff velocity terms with the Munk moment.
//! - [`kirchhoff`]: a free body's step in ideal fluid by the implicit midpoint rule, which keeps
//!   its energy and its impulses.
//! - [`reactive`]: Lighthill's lateral added mass and trailing-edge force.
//! - [`fin`]: blade-element fins with their coefficient laws and planforms.
//! - [`mujoco_fluid`]: MuJoCo's ellipsoid fluid model, for users bringing `fluidcoef` values.
//! - [`inertia_box`]: MuJoCo's inertia-box fluid model, the one its models get from `<option density
//!   viscosity>` alone.
//! - [`buoyancy`]: buoyancy at the centre of buoyancy and weight at the centre of mass.
//! - [`shape`]: link geometry (volume, inertia, enclosing ellipsoid).

pub mod acceleration_form;
pub mod added_mass;
pub mod buoyancy;
pub mod drag;
pub mod fin;
pub mod inertia_box;
pub mod kinematics;
pub mod kirchhoff;
pub mod mujoco_fluid;
pub mod reactive;
pub mod shape;
pub mod wrench;

pub use acceleration_form::AddedMassForm;
pub use added_mass::AddedMassMatrices;
pub use kinematics::BodyVelocity;
pub use shape::Shape;
pub use wrench::Wrench;

pub use glam::DVec3;

/// Standard gravity, m/s^2 (`docs/physics.md`: g = 9.81).
pub const GRAVITY: f64 = 9.81;
