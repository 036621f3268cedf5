//! Built-in force models that any link of any morphology opts into from its scene's `attach`
//! entries, registered exactly as a plugin's are ([`Registry::add_link_force_model`](crate::Registry)):
//! one module each, one line in [`Registry::with_builtins`](crate::Registry::with_builtins).

pub(crate) mod inertia_box;
pub(crate) mod linear_damping;
