//! Force models: the table of models ([`ForceModels`]), the per-link wrench accumulator with one
//! entry per model ([`LinkWrench`]), which models each link carries ([`LinkModels`]), and the
//! built-in models, one module each under `models/`, listed in summation order in `builtin.rs`.

mod builtin;
mod extra;
pub(crate) mod models;
mod table;
mod wrench;

pub(crate) use builtin::{BUILTINS, LinkInput, register_builtins};
pub use extra::ExtraForce;
pub use models::added_mass::{AddedMass, KirchhoffStepped};
pub use models::applied::{AppliedLoad, HeldLoad};
pub use models::buoyancy::Buoyancy;
pub use models::drag::{Drag, DragLaw};
pub use models::fin::Fin;
pub use models::fluid::EllipsoidFluidModel;
pub use models::reactive::TrailingEdge;
pub use table::{
    ForceModelId, ForceModelInfo, ForceModels, MAX_FORCE_MODELS, ModelParameters, Parameter, ParameterReader,
    ParameterValue, TableError,
};
pub use wrench::{LinkModels, LinkWrench};
