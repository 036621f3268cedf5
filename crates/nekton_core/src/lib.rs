//! Nekton's engine core: ECS components for robots, links, joints and force models; the rapier
//! bridge (the only code that touches rapier state); the step schedule; the spawning API that
//! morphologies call; and the metrics of a run.
//!
//! The step is one schedule of seven chained sets (see [`StepSet`]); [`Engine`] owns the world
//! and runs it. Core knows no file format, no plugin and no recorder.

pub mod attitude;
mod bridge;
mod components;
mod computed_torque;
mod control;
mod engine;
mod error;
mod extensions;
mod forces;
mod measure;
mod prescribed;
mod robot_wrench;
mod schedule;
mod spawn;
mod steering;
mod towing;
mod validate;
mod water;

pub use bridge::{FRICTION, LinkBody, PhysicsBridge, PoolSpec, RobotContacts};
pub use components::{
    ImplicitServo, Joint, JointKind, JointMotor, JointServo, JointState, JointTarget, Link, LinkState, Robot,
    TorqueMotor,
};
pub use computed_torque::ComputedTorque;
pub use control::{Deployable, Deployment, Gait, GaitLaw, Retractable, RobotGait, Track};
pub use engine::{Engine, EngineSettings, JointReport, LinkReport, ModelReport, RobotReport};
pub use error::{Divergence, DivergenceReason, EngineError, SpawnError};
pub use extensions::{Extensions, LinkContext, LinkForce};
pub use forces::{
    AddedMass, AppliedLoad, Buoyancy, Drag, DragLaw, EllipsoidFluidModel, ExtraForce, Fin, ForceModelId,
    ForceModelInfo, ForceModels, HeldLoad, LinkModels, LinkWrench, MAX_FORCE_MODELS, ModelParameters, Parameter,
    ParameterReader, ParameterValue, TableError, TrailingEdge,
};
pub use measure::{CycleRecord, JointMetrics, MetricSpec, RobotMetrics, RobotSummary};
pub use prescribed::{PrescribedLink, PrescribedMotion, PrescribedState};
pub use schedule::StepSet;
pub use spawn::{Control, DeploymentSpec, JointSpec, LinkSpec, LoadSpec, Mount, RobotSpec, StartMotion};
pub use steering::{GaitParameter, HeldCommand};
pub use towing::{Carriage, CarriageGains, Towing, WaveJoint};
pub use validate::{Problem, SpecError, SpecPlace, rules};
pub use water::{SimClock, Water};

pub use bevy_ecs;
pub use nekton_gait as gait;
pub use nekton_hydro as hydro;
