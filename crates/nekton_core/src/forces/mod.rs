//! Force models: the table of models ([`ForceModels`]), the per-link wrench accumulator with one
//! entry per model ([`LinkWrench`]), which models each link carries ([`LinkModels`]), and the
//! built-in models' components.

mod builtin;
mod components;
mod extra;
mod table;
mod wrench;

pub(crate) use builtin::builtin_models;
pub use components::{
    AddedMass, AppliedLoad, Buoyancy, Drag, DragLaw, EllipsoidFluidModel, Fin, KirchhoffStepped, TrailingEdge,
};
pub use extra::ExtraForce;
pub use table::{
    ForceModelId, ForceModelInfo, ForceModels, MAX_FORCE_MODELS, ModelParameters, Parameter, ParameterReader,
    ParameterValue, TableError,
};
pub use wrench::{LinkModels, LinkWrench};
