//! Nekton: a simulation engine for bio-inspired underwater robots.
//!
//! This facade re-exports the engine's crates:
//! - [`hydro`]: pure hydrodynamic force models (drag, added mass, buoyancy);
//! - [`gait`]: pure gait kinematics and control laws;
//! - [`core`]: ECS components, the rapier bridge, the step schedule, the spawning API;
//! - [`scene`]: RON scenes with located errors, the morphology registry, the `chain` morphology;
//! - [`run`]: running a scene in-process: the run loop, the recorder trait, CSV and in-memory
//!   recorders;
//! - [`rerun`]: recording runs for the Rerun viewer, and reading recordings back (the cargo
//!   feature `recording`, on by default);
//! - [`cli`]: the command line;
//! - [`fish`]: the `fish` morphology plugin (plugins/nekton_fish);
//! - [`labriform`]: the `labriform` morphology plugin (plugins/nekton_labriform).

pub use nekton_cli as cli;
pub use nekton_core as core;
pub use nekton_gait as gait;
pub use nekton_hydro as hydro;
#[cfg(feature = "recording")]
pub use nekton_rerun as rerun;
pub use nekton_run as run;
pub use nekton_scene as scene;
pub use nekton_validate as validate;

pub use nekton_fish as fish;
pub use nekton_labriform as labriform;
pub use nekton_sealion as sealion;

/// The shipped registry: the built-ins (`chain`, the built-in force models and gaits) and every
/// plugin under plugins/.
#[must_use]
pub fn registry() -> nekton_scene::Registry {
    nekton_shipped::registry()
}
