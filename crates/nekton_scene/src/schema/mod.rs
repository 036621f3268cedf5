//! The scene file: its schema (version 1) and loading.
//!
//! ```ron
//! (
//!     version: 1,
//!     water: (density: 1000.0, viscosity: 1.0e-3, current: (0.0, 0.0, 0.0)),
//!     gravity: 9.81,
//!     dt: 0.001,
//!     duration: 10.0,
//!     robots: [
//!         (name: "fish", morphology: "chain", pose: (position: (0.0, 0.0, 0.5)),
//!          gait: PhaseLag(amplitude_deg: 20.0, frequency: 1.0, phase_lag_deg: 60.0),
//!          params: (links: [...], joints: [...])),
//!     ],
//! )
//! ```

mod file;
mod robot;
mod settings;

use crate::assign::Assignment;
use crate::checker::Checker;
use crate::error::{Location, SceneError, SceneWarning};
use crate::located::{SceneSource, ron_options};
use crate::reference::PublishedSpeed;
use crate::registry::Registry;
use file::{SceneFile, VersionProbe};
use nekton_core::{Engine, EngineSettings, Extensions, RobotSpec, SpawnError};
use robot::SceneContext;
use ron::value::RawValue;

/// The scene schema version this build reads.
pub const SCHEMA_VERSION: u32 = 1;

/// A scene that parsed and validated: ready to build an engine.
#[derive(Clone, Debug)]
pub struct LoadedScene {
    /// The text it was read from: the file's with the assignments made (the locations below, and
    /// the warnings', are in the file as given).
    pub source: SceneSource,
    /// World settings.
    pub settings: EngineSettings,
    /// Simulated duration, s.
    pub duration: f64,
    /// Recording rate, Hz (`None`: every step).
    pub record_hz: Option<f64>,
    /// The robots, in file order.
    pub robots: Vec<RobotSpec>,
    /// Each robot's published speed (its `reference`), in file order.
    pub references: Vec<Option<PublishedSpeed>>,
    /// Where each robot starts in the file.
    pub robot_locations: Vec<Location>,
    /// Where each robot's pose is written (its entry's start when it has none): where an error of
    /// its place in the pool is shown.
    pub pose_locations: Vec<Location>,
    /// For each robot, the assignment (its index among those given, and it) that set its pose or
    /// a value in it, if one did: an error of its place in the pool names it instead.
    pose_sets: Vec<Option<(usize, Assignment)>>,
    /// The force models and controllers of the registry it was read with (the built-ins and the
    /// plugins'), which every engine built from it gets.
    pub extensions: Extensions,
    /// Values that have no effect where they are (a load on a prescribed robot, a buoyancy
    /// offset without a volume, a pool with contacts off), located like errors: `nekton check`
    /// and `nekton run` print them, and refuse the scene with `--deny-warnings`.
    pub warnings: Vec<SceneWarning>,
    /// Each robot's origins, in file order: what its morphology built each part from (an
    /// imported file's elements and lines), for `nekton inspect`; empty for most morphologies.
    pub origins: Vec<Vec<String>>,
}

/// Why a recording rate has no effect on a run that records nothing: the scene's `record_hz`
/// ([`LoadedScene::unused_recording_rate`]) or `nekton run --record-hz`.
pub const NOTHING_RECORDED: &str = "has no effect: this run records nothing (give --csv, --rrd, --spawn or --connect)";

impl LoadedScene {
    /// The warning that the scene's `record_hz` has no effect, for a run that records nothing (no
    /// CSV, no viewer); `None` when the scene sets no rate.
    #[must_use]
    pub fn unused_recording_rate(&self) -> Option<SceneWarning> {
        self.record_hz?;
        let whole = RawValue::from_ron(&self.source.text).ok()?;
        SceneWarning::from_located(
            Checker::new(&self.source, whole, "").error("record_hz", NOTHING_RECORDED).unprefixed(),
        )
    }

    /// A fresh engine with every robot spawned.
    pub fn build_engine(&self) -> Result<Engine, SceneError> {
        let whole = |field: &str, message: String| SceneError::Invalid {
            location: self.source.location_at(0),
            field: field.to_owned(),
            message,
        };
        let mut engine =
            Engine::with_extensions(self.settings, &self.extensions).map_err(|e| whole("settings", e.to_string()))?;
        for (i, ((spec, location), pose)) in
            self.robots.iter().zip(&self.robot_locations).zip(&self.pose_locations).enumerate()
        {
            let name = spec.name.clone();
            let pose_set = self.pose_sets.get(i).and_then(Option::as_ref);
            engine.spawn_robot(spec.clone()).map_err(|e| match e {
                SpawnError::OutsidePool { .. } | SpawnError::Overlap { .. } => match pose_set {
                    Some((index, set)) => SceneError::Set {
                        index: *index,
                        path: set.path.clone(),
                        value: set.value.clone(),
                        at: None,
                        field: format!("robots[{name}].pose"),
                        message: e.to_string(),
                    },
                    None => SceneError::Invalid {
                        location: pose.clone(),
                        field: format!("robots[{name}].pose"),
                        message: e.to_string(),
                    },
                },
                _ => SceneError::Invalid {
                    location: location.clone(),
                    field: format!("robots[{name}]"),
                    message: e.to_string(),
                },
            })?;
        }
        Ok(engine)
    }
}

/// Reads and validates the scene at `path`.
pub fn load_scene(path: &str, registry: &Registry) -> Result<LoadedScene, SceneError> {
    load_scene_with(path, registry, &[])
}

/// Reads the scene at `path`, sets the values the assignments give (`--set PATH=VALUE`, see
/// [`assign`](crate::assign)), and validates it.
pub fn load_scene_with(path: &str, registry: &Registry, assignments: &[Assignment]) -> Result<LoadedScene, SceneError> {
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io { path: path.to_owned(), source })?;
    load_source_with(&SceneSource::new(path, text), registry, assignments)
}

/// Validates a scene given as text, with `assignments` applied first (in order).
///
/// An error in what an assignment wrote, or of a value it set, names the assignment
/// ([`SceneError::Set`]); every other error, and every warning and location of the scene read,
/// is at its place in the file as given (a value set earlier on a line moves nothing after it).
///
/// # Errors
/// As [`load_scene_with`], but for reading the file.
pub fn load_source_with(
    source: &SceneSource,
    registry: &Registry,
    assignments: &[Assignment],
) -> Result<LoadedScene, SceneError> {
    if assignments.is_empty() {
        return read_scene(source, registry);
    }
    let (changed, edits) = crate::assign::assigned(source, assignments)?;
    let mut scene = read_scene(&changed, registry).map_err(|e| edits.tell(&changed, source, e))?;
    scene.warnings =
        std::mem::take(&mut scene.warnings).into_iter().map(|w| edits.tell_warning(&changed, source, w)).collect();
    scene.pose_sets = scene.pose_locations.iter().map(|at| edits.set_in(&changed, at, "pose")).collect();
    for location in scene.robot_locations.iter_mut().chain(scene.pose_locations.iter_mut()) {
        *location = edits.file_location(&changed, source, location);
    }
    Ok(scene)
}

/// Validates a scene given as text.
pub fn load_scene_str(source: SceneSource, registry: &Registry) -> Result<LoadedScene, SceneError> {
    read_scene(&source, registry)
}

/// Validates a scene given as text (the read scene holds a copy of it).
fn read_scene(source: &SceneSource, registry: &Registry) -> Result<LoadedScene, SceneError> {
    let options = ron_options();
    let probe: VersionProbe<'_> = options.from_str(&source.text).map_err(|e| source.syntax_error(0, &e))?;
    let whole = RawValue::from_ron(&source.text).map_err(|e| source.syntax_error(0, &e))?;
    let top = Checker::new(source, whole, "");
    if probe.version != SCHEMA_VERSION {
        return Err(top
            .error(
                "version",
                format!("this build reads scene version {SCHEMA_VERSION}, the file says {}", probe.version),
            )
            .unprefixed());
    }
    let file: SceneFile<'_> = options.from_str(&source.text).map_err(|e| source.syntax_error(0, &e))?;
    debug_assert_eq!(file.version, probe.version, "the version was read by the probe");
    let settings = settings::read(&file, &top, &Checker::new(source, probe.water.unwrap_or(whole), "water"))?;
    if file.robots.is_empty() {
        return Err(top.error("robots", "expected at least one robot").unprefixed());
    }
    let scene = SceneContext { source, registry, water: settings.engine.water, dt: settings.engine.dt };
    let mut robots: Vec<RobotSpec> = Vec::new();
    let mut references = Vec::new();
    let mut read = nekton_core::rules::RobotNames::default();
    let mut robot_locations = Vec::new();
    let mut pose_locations = Vec::new();
    let mut origins = Vec::new();
    // Every robot is read, so that one check reports every robot's errors.
    let mut errors: Vec<SceneError> = Vec::new();
    let mut warnings: Vec<SceneWarning> =
        settings.warnings.into_iter().filter_map(SceneWarning::from_located).collect();
    for raw in &file.robots {
        match robot::read(raw, &scene, &read) {
            Ok(robot) => {
                let at = source.location_of(raw);
                read.insert(&robot.spec.name, at.clone());
                robot_locations.push(at);
                pose_locations.push(source.field_location(raw, "pose"));
                robots.push(robot.spec);
                references.push(robot.reference);
                origins.push(robot.origins);
                warnings.extend(robot.warnings.into_iter().filter_map(SceneWarning::from_located));
            }
            Err(e) => errors.extend(e.into_all()),
        }
    }
    if !errors.is_empty() {
        return Err(SceneError::from_all(errors));
    }
    Ok(LoadedScene {
        source: source.clone(),
        settings: settings.engine,
        duration: settings.duration,
        record_hz: settings.record_hz,
        robots,
        references,
        pose_sets: vec![None; robot_locations.len()],
        robot_locations,
        pose_locations,
        extensions: registry.extensions().clone(),
        warnings,
        origins,
    })
}
