//! The scene file's fields as serde reads them (version 1); unknown fields are refused.

use crate::attach::AttachEntry;
use crate::checker::Vec3Spec;
use crate::specs::{AddedMassSpec, DragSpec, LoadEntry, MountSpec, PoseSpec};
use ron::value::RawValue;
use serde::Deserialize;

/// What the loader reads before the whole file: the version, and the `water` block's text (so
/// that its fields' errors are located in it).
#[derive(Deserialize)]
pub(super) struct VersionProbe<'a> {
    pub version: u32,
    #[serde(borrow, default)]
    pub water: Option<&'a ron::value::RawValue>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub(super) struct WaterSpec {
    #[serde(default = "fresh_water_density")]
    pub density: f64,
    #[serde(default = "water_viscosity")]
    pub viscosity: f64,
    #[serde(default)]
    pub current: Vec3Spec,
}

fn fresh_water_density() -> f64 {
    1000.0
}
fn water_viscosity() -> f64 {
    1.0e-3
}
fn default_gravity() -> f64 {
    nekton_hydro::GRAVITY
}
fn default_dt() -> f64 {
    1.0e-3
}

impl Default for WaterSpec {
    fn default() -> Self {
        Self { density: fresh_water_density(), viscosity: water_viscosity(), current: (0.0, 0.0, 0.0) }
    }
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub(super) struct SolverSpec {
    #[serde(default = "one")]
    pub iterations: usize,
    #[serde(default = "fifty")]
    pub max_speed: f64,
    #[serde(default = "two_thousand")]
    pub max_angular_speed: f64,
}

fn one() -> usize {
    1
}
fn fifty() -> f64 {
    50.0
}
fn two_thousand() -> f64 {
    2000.0
}

impl Default for SolverSpec {
    fn default() -> Self {
        Self { iterations: one(), max_speed: fifty(), max_angular_speed: two_thousand() }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SceneFile<'a> {
    pub version: u32,
    #[serde(default)]
    pub water: WaterSpec,
    #[serde(default = "default_gravity")]
    pub gravity: f64,
    #[serde(default = "default_dt")]
    pub dt: f64,
    pub duration: f64,
    #[serde(default)]
    pub record_hz: Option<f64>,
    #[serde(default)]
    pub solver: SolverSpec,
    #[serde(default)]
    pub pool: Option<PoolEntry>,
    #[serde(default)]
    pub contacts: Option<bool>,
    #[serde(borrow)]
    pub robots: Vec<&'a RawValue>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub(super) struct PoolEntry {
    pub size: Vec3Spec,
    #[serde(default = "yes")]
    pub walls: bool,
    #[serde(default)]
    pub lid: bool,
}

fn yes() -> bool {
    true
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RobotEntry<'a> {
    pub name: String,
    pub morphology: String,
    #[serde(default)]
    pub pose: PoseSpec,
    #[serde(default)]
    pub mount: Option<MountSpec>,
    #[serde(default)]
    pub mount_armature: Option<Vec<f64>>,
    #[serde(default)]
    pub mount_anchor: Option<Vec3Spec>,
    #[serde(borrow, default)]
    pub gait: Option<&'a RawValue>,
    #[serde(default)]
    pub control: ControlEntry,
    #[serde(default)]
    pub loads: Vec<LoadEntry>,
    #[serde(default)]
    pub overrides: Vec<OverrideEntry>,
    #[serde(borrow, default)]
    pub attach: Vec<AttachEntry<'a>>,
    #[serde(default)]
    pub metrics: Option<MetricsEntry>,
    #[serde(default)]
    pub reference: Option<crate::reference::ReferenceEntry>,
    #[serde(borrow)]
    pub params: &'a RawValue,
}

/// How a robot's servos follow its gait: `Pd` (the default) or `ComputedTorque`.
#[derive(Deserialize, Clone, Copy, Default)]
#[serde(rename = "Control")]
pub(super) enum ControlEntry {
    #[default]
    Pd,
    ComputedTorque,
}

/// How a robot's metrics are taken: settling time (s), cycle period (s; default the gait's), and
/// whether it swims by beating its tail (default: as its gait says).
#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub(super) struct MetricsEntry {
    pub settling: f64,
    #[serde(default)]
    pub period: Option<f64>,
    #[serde(default)]
    pub tail_beat: Option<bool>,
}

/// Coefficients of one link replaced after its morphology built it.
#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(super) struct OverrideEntry {
    pub link: String,
    #[serde(default)]
    pub drag: Option<Vec<DragSpec>>,
    #[serde(default)]
    pub added_mass: Option<AddedMassSpec>,
    #[serde(default)]
    pub implicit_drag: Option<bool>,
}
