//! What a plugin crate needs, in one import: `use nekton_scene::prelude::*;` brings the traits a
//! plugin implements ([`Plugin`], [`Morphology`], [`ForceAttachment`], [`GaitFactory`]), what it
//! registers into ([`Registry`]) and is handed ([`PluginContext`], [`GaitContext`]), the specs it
//! builds a robot from ([`LinkSpec`], [`JointSpec`], [`JointKind`], [`RobotBody`], [`BodyMount`],
//! [`Mount`], [`TorqueMotor`], [`DragLaw`], [`ServoSpec`]), a force model's pieces ([`ForceModelInfo`], [`ExtraForce`], [`LinkContext`],
//! [`ModelParameters`], [`Parameter`], [`Wrench`]), a gait's ([`GaitLaw`]), the pure models it
//! may use ([`Shape`], [`added_mass`], [`SlenderDrag`]), the errors it returns ([`SceneError`],
//! [`RegistryError`]) and the types of its parameters ([`DVec3`], [`RawValue`]).
//! `docs/plugins.md` walks through a plugin with it; `examples/lab` is that plugin.

pub use crate::{
    BodyMount, ForceAttachment, GaitContext, GaitFactory, Morphology, Plugin, PluginContext, Registry, RegistryError,
    RobotBody, SceneError, ServoSpec, inertia_box_force,
};
pub use glam::DVec3;
pub use nekton_core::{
    DragLaw, ExtraForce, ForceModelInfo, GaitLaw, JointKind, JointSpec, LinkContext, LinkSpec, ModelParameters, Mount,
    Parameter, TorqueMotor,
};
pub use nekton_hydro::drag::SlenderDrag;
pub use nekton_hydro::{Shape, Wrench, added_mass};
pub use ron::value::RawValue;
