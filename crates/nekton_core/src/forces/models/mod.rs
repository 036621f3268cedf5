//! The built-in force models, one module each: its component (what a link carries), its system
//! (what it adds to the link's wrench each step), what `nekton inspect` shows of it, and how it
//! is put on a link whose spec asks for it. `super::builtin` lists them in summation order.

pub(crate) mod actuator;
pub(crate) mod added_mass;
pub(crate) mod applied;
pub(crate) mod buoyancy;
pub(crate) mod drag;
pub(crate) mod fin;
pub(crate) mod fluid;
pub(crate) mod reactive;
pub(crate) mod weight;

use crate::components::LinkState;
use crate::control::Deployable;
use crate::water::Water;
use nekton_hydro::BodyVelocity;

/// The deployment factor of a link (1 when it is not deployable).
fn deployed(deployable: Option<&Deployable>) -> f64 {
    deployable.map_or(1.0, |d| d.factor)
}

/// A link's velocity relative to the water, body frame (`docs/physics.md`, preamble).
pub(crate) fn body_velocity(state: &LinkState, water: &Water) -> BodyVelocity {
    BodyVelocity::relative_to_water(
        state.rotation_f64(),
        state.linear_velocity.as_dvec3(),
        state.angular_velocity.as_dvec3(),
        water.current,
    )
}
