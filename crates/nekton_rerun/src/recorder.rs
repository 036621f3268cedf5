//! The recorder: reads the engine's components at the sampled steps and logs them.

use crate::events::milestones;
use crate::trail::Trail;
use crate::{RecorderError, blueprint, paths, shapes};
use bevy_ecs::prelude::{Entity, World};
use nekton_core::{
    Engine, Fin, ForceModelId, ForceModels, Joint, JointMetrics, JointState, JointTarget, Link, LinkModels, LinkState,
    LinkWrench, PoolSpec, Robot, RobotMetrics, Water,
};
use nekton_run::{RecordError, RunEvent};
use rerun::{
    Arrows3D, Color, EntityPath, Quaternion, RecordingStream, Scalars, TextDocument, TextLog, Transform3D,
    ViewCoordinates,
};

/// How long the end of a run waits for the sink to take the rest of the recording, s (a viewer
/// that never started would otherwise keep it waiting).
const FINISH_TIMEOUT_S: u64 = 30;

/// A force of this fraction of the robot's dry weight is drawn one body length long.
pub const ARROW_WEIGHT_FRACTION: f64 = 0.1;

/// One colour per robot, in spawn order (cycled).
/// Muted, so that the saturated force arrows stand out on the bodies and trails.
const PALETTE: [[u8; 3]; 7] =
    [[70, 110, 160], [40, 140, 140], [190, 170, 130], [110, 120, 140], [140, 100, 70], [130, 130, 60], [150, 110, 130]];

/// One force model's arrow on a link.
struct ArrowEntry {
    model: ForceModelId,
    path: EntityPath,
    color: [u8; 3],
    /// The model has acted on the link (a non-zero force) so far: only then is it drawn.
    active: bool,
}

/// Entity paths are parsed and hashed once, at the start, not at every sample.
struct LinkEntry {
    entity: Entity,
    pose: EntityPath,
    /// The models attached to the link, in id order.
    arrows: Vec<ArrowEntry>,
}

struct JointEntry {
    entity: Entity,
    name: String,
    /// angle, target, torque.
    series: [EntityPath; 3],
    saturated: bool,
}

struct RobotEntry {
    name: String,
    entity: Entity,
    robot: Robot,
    root: Entity,
    /// Timed events still to come, latest first: (time, text).
    milestones: Vec<(f64, String)>,
    /// Cycles already logged.
    cycles_logged: usize,
    links: Vec<LinkEntry>,
    joints: Vec<JointEntry>,
    /// Metres of arrow per newton: one body length for [`ARROW_WEIGHT_FRACTION`] of the robot's
    /// dry weight.
    arrow_scale: f64,
    trail: Trail,
    speed: EntityPath,
    power: EntityPath,
    /// The run summary's U, St and A/L.
    metrics: [EntityPath; 3],
    /// The cycles table's mean speed, surge and positive work.
    cycle: [EntityPath; 3],
}

/// The run summary's metrics so far, and the cycles completed since the last sample.
fn log_metrics(
    rec: &RecordingStream,
    robot: &mut RobotEntry,
    metrics: &RobotMetrics,
    time: f64,
    water: &Water,
) -> Result<(), RecorderError> {
    let summary = metrics.summary(&robot.robot, time, water);
    let speed = (summary.cycles > 0).then_some(summary.forward_speed);
    for (path, value) in robot.metrics.iter().zip([speed, summary.strouhal, summary.amplitude_ratio]) {
        if let Some(value) = value {
            rec.log(path.clone(), &Scalars::single(value))?;
        }
    }
    for cycle in &metrics.cycles[robot.cycles_logged.min(metrics.cycles.len())..] {
        for (path, value) in robot.cycle.iter().zip([cycle.mean_speed, cycle.surge, cycle.positive_work]) {
            rec.log(path.clone(), &Scalars::single(value))?;
        }
    }
    robot.cycles_logged = metrics.cycles.len();
    Ok(())
}

/// Records a run for the Rerun viewer (see the crate documentation for the entity paths): a
/// [`nekton_run::Recorder`] that `run_scene` samples, then [`RerunRecorder::close`]d.
pub struct RerunRecorder {
    rec: RecordingStream,
    robots: Vec<RobotEntry>,
    /// The viewer layout, sent after the first sample.
    layout: Option<Vec<blueprint::RobotLayout>>,
    /// The robot whose following view opens first ([`RerunRecorder::follow`]).
    follow: Option<String>,
}

/// The arrows of a robot's links left out of the 3D view at first (models not `shown`), as
/// entity paths.
fn hidden_arrows(world: &World, robot: &Robot, table: &ForceModels) -> Vec<String> {
    let mut paths = Vec::new();
    for &entity in &robot.links {
        let (Some(link), Some(models)) = (world.get::<Link>(entity), world.get::<LinkModels>(entity)) else { continue };
        for &model in &models.0 {
            let info = table.info(model);
            if !info.shown {
                paths.push(paths::force(&robot.name, &link.name, &info.name));
            }
        }
    }
    paths
}

fn robots_in_order(world: &World) -> Vec<(Entity, Robot)> {
    let mut robots: Vec<(Entity, Robot)> = world
        .try_query::<(Entity, &Robot)>()
        .map(|mut q| q.iter(world).map(|(e, r)| (e, r.clone())).collect())
        .unwrap_or_default();
    robots.sort_by_key(|(_, r)| r.order);
    robots
}

impl RerunRecorder {
    /// Starts a recording of `engine`'s scene: logs the static geometry (pool, link shapes) and a
    /// first text entry; the viewer layout follows the first sample.
    ///
    /// # Errors
    /// The SDK's error if logging fails.
    pub fn new(rec: RecordingStream, engine: &Engine, scene: &str) -> Result<Self, RecorderError> {
        // Wall-clock time would make two recordings of one scene differ: simulated time only.
        rec.set_log_time_enabled(false);
        let world = engine.world();
        rec.log_static("world", &ViewCoordinates::RIGHT_HAND_Z_UP())?;
        if let Some(pool) = world.get_resource::<PoolSpec>() {
            shapes::log_pool(&rec, pool)?;
        }
        let gravity = world.get_resource::<Water>().map_or(nekton_core::hydro::GRAVITY, |w| w.gravity);
        let mut robots = Vec::new();
        let mut layouts = Vec::new();
        for (k, (entity, robot)) in robots_in_order(world).into_iter().enumerate() {
            let [r, g, b] = PALETTE[k % PALETTE.len()];
            let color = Color::from_rgb(r, g, b);
            let mut links = Vec::new();
            for &entity in &robot.links {
                let Some(link) = world.get::<Link>(entity) else { continue };
                shapes::log_link_shape(&rec, &robot.name, &link.name, &link.shape, color)?;
                if let Some(Fin(fin)) = world.get::<Fin>(entity) {
                    shapes::log_fin(&rec, &robot.name, &link.name, fin, color)?;
                }
                let table = engine.force_models();
                let arrows = world
                    .get::<LinkModels>(entity)
                    .map(|m| m.0.as_slice())
                    .unwrap_or_default()
                    .iter()
                    .map(|&model| {
                        let info = table.info(model);
                        let path = paths::force(&robot.name, &link.name, &info.name).into();
                        ArrowEntry { model, path, color: info.color, active: false }
                    })
                    .collect();
                links.push(LinkEntry { entity, pose: paths::link(&robot.name, &link.name).into(), arrows });
            }
            let joints: Vec<JointEntry> = robot
                .joints
                .iter()
                .filter_map(|&entity| {
                    let joint = world.get::<Joint>(entity)?;
                    let series = ["angle", "target", "torque"]
                        .map(|what| paths::joint_plot(&robot.name, &joint.name, what).into());
                    Some(JointEntry { entity, name: joint.name.clone(), series, saturated: false })
                })
                .collect();
            let spec = world.get::<RobotMetrics>(entity).map(|m| m.spec);
            layouts.push(blueprint::RobotLayout {
                name: robot.name.clone(),
                hidden_arrows: hidden_arrows(world, &robot, engine.force_models()),
                joints: joints.iter().map(|j| j.name.clone()).collect(),
                cycles_after: spec.filter(|s| s.period.is_some()).map(|s| s.settling),
                tail_beat: spec.is_some_and(|s| s.tail_beat != Some(false)),
            });
            let weight = robot.dry_mass * gravity;
            robots.push(RobotEntry {
                name: robot.name.clone(),
                entity,
                milestones: milestones(world, entity, &robot),
                cycles_logged: 0,
                root: robot.root,
                links,
                joints,
                arrow_scale: if weight > 0.0 { robot.body_length / (ARROW_WEIGHT_FRACTION * weight) } else { 1.0 },
                trail: Trail::new(&robot.name, color),
                speed: paths::plot(&robot.name, "speed").into(),
                power: paths::plot(&robot.name, "power").into(),
                metrics: ["metrics/U", "metrics/St", "metrics/A_L"].map(|what| paths::plot(&robot.name, what).into()),
                cycle: ["cycle/mean_speed", "cycle/surge", "cycle/positive_work"]
                    .map(|what| paths::plot(&robot.name, what).into()),
                robot,
            });
        }
        let recorder = Self { rec, robots, layout: Some(layouts), follow: None };
        recorder.set_time(engine);
        recorder.rec.log(
            paths::EVENTS,
            &TextLog::new(format!("{scene}: {} robots, dt = {} s", recorder.robots.len(), engine.dt()))
                .with_level("INFO"),
        )?;
        Ok(recorder)
    }

    /// Opens the viewer on a camera that follows `robot` (its view first among the 3D tabs),
    /// instead of the whole pool.
    ///
    /// # Errors
    /// [`RecorderError::NoSuchRobot`] when the scene has no robot of that name.
    pub fn follow(&mut self, robot: &str) -> Result<(), RecorderError> {
        if !self.robots.iter().any(|r| r.name == robot) {
            let names: Vec<&str> = self.robots.iter().map(|r| r.name.as_str()).collect();
            return Err(RecorderError::NoSuchRobot { robot: robot.to_owned(), robots: names.join(", ") });
        }
        self.follow = Some(robot.to_owned());
        Ok(())
    }

    fn set_time(&self, engine: &Engine) {
        self.rec.set_time_sequence(paths::TIMELINE_STEP, engine.steps() as i64);
        self.rec.set_duration_secs(paths::TIMELINE_TIME, engine.time());
    }

    /// Samples the engine's current step: link poses, force arrows, head trails, scalars, and a
    /// text entry for every joint that reached its torque limit since the last sample.
    fn record(&mut self, engine: &Engine) -> Result<(), RecorderError> {
        self.set_time(engine);
        let world = engine.world();
        for robot in &mut self.robots {
            for link in &mut robot.links {
                let Some(state) = world.get::<LinkState>(link.entity) else { continue };
                self.rec.log(
                    link.pose.clone(),
                    &Transform3D::from_translation_rotation(
                        state.position.to_array(),
                        Quaternion::from_xyzw(state.rotation.to_array()),
                    ),
                )?;
                let Some(wrench) = world.get::<LinkWrench>(link.entity) else { continue };
                let to_link = state.rotation_f64().inverse();
                for arrow in &mut link.arrows {
                    let force = wrench.of(arrow.model).force;
                    if !arrow.active && force != glam::DVec3::ZERO {
                        arrow.active = true;
                        let [r, g, b] = arrow.color;
                        self.rec.log_static(
                            arrow.path.clone(),
                            &Arrows3D::update_fields().with_colors([Color::from_rgb(r, g, b)]),
                        )?;
                    }
                    if arrow.active {
                        let vector = (to_link * force * robot.arrow_scale).as_vec3();
                        self.rec.log(arrow.path.clone(), &Arrows3D::from_vectors([vector.to_array()]))?;
                    }
                }
            }
            let Some(root) = world.get::<LinkState>(robot.root) else { continue };
            robot.trail.extend(&self.rec, &robot.name, root.position.to_array())?;
            self.rec.log(paths::follow(&robot.name), &Transform3D::from_translation(root.position.to_array()))?;
            self.rec.log(robot.speed.clone(), &Scalars::single(f64::from(root.linear_velocity.length())))?;
            let mut power = 0.0;
            for joint in &mut robot.joints {
                let state = world.get::<JointState>(joint.entity).copied().unwrap_or_default();
                let target = world.get::<JointTarget>(joint.entity).copied().unwrap_or_default();
                power += world.get::<JointMetrics>(joint.entity).map_or(0.0, |m| m.power);
                for (path, value) in joint.series.iter().zip([state.angle, target.angle, state.torque]) {
                    self.rec.log(path.clone(), &Scalars::single(value))?;
                }
                if state.saturated && !joint.saturated {
                    self.rec.log(
                        paths::EVENTS,
                        &TextLog::new(format!(
                            "{}: joint {} at its torque limit ({:.4} N m) at t = {:.4} s",
                            robot.name,
                            joint.name,
                            state.torque,
                            engine.time()
                        ))
                        .with_level("WARN"),
                    )?;
                }
                joint.saturated = state.saturated;
            }
            self.rec.log(robot.power.clone(), &Scalars::single(power))?;
            while robot.milestones.last().is_some_and(|(at, _)| *at <= engine.time()) {
                let (_, text) = robot.milestones.pop().expect("checked");
                self.rec.log(paths::EVENTS, &TextLog::new(text).with_level("INFO"))?;
            }
            if let Some(metrics) = world.get::<RobotMetrics>(robot.entity) {
                log_metrics(&self.rec, robot, metrics, engine.time(), world.resource::<Water>())?;
            }
        }
        Ok(())
    }

    /// Logs the scene file the run was built from, statically at `scene`, with a line on how it
    /// was run (`run`: duration, step, recording rate), so that a recording says what produced it.
    ///
    /// # Errors
    /// The SDK's error if logging fails.
    pub fn scene_source(&self, name: &str, text: &str, run: &str) -> Result<(), RecorderError> {
        let version = env!("CARGO_PKG_VERSION");
        let markdown = format!("# {name}\n\nRecorded by Nekton {version}. {run}\n\n```ron\n{text}\n```\n");
        self.rec.log_static(paths::SCENE, &TextDocument::from_markdown(markdown))?;
        Ok(())
    }

    /// Logs the run summary table (as `nekton run` prints it) at `summary`, at the current step.
    ///
    /// # Errors
    /// The SDK's error if logging fails.
    pub fn summary(&self, engine: &Engine, table: &str) -> Result<(), RecorderError> {
        self.set_time(engine);
        self.rec.log(paths::SUMMARY, &TextDocument::from_markdown(format!("```text\n{table}\n```\n")))?;
        Ok(())
    }

    /// Flushes everything to the sink and closes it.
    ///
    /// # Errors
    /// The sink's error if the data could not be written.
    pub fn close(self) -> Result<(), RecorderError> {
        match self.rec.flush_with_timeout(std::time::Duration::from_secs(FINISH_TIMEOUT_S)) {
            Ok(()) => {
                self.rec.disconnect();
                Ok(())
            }
            Err(rerun::sink::SinkFlushError::Timeout) => {
                // Closing or dropping the stream would wait for the viewer without end: leave it to
                // the process's exit.
                std::mem::forget(self.rec);
                Err(RecorderError::Undelivered { seconds: FINISH_TIMEOUT_S })
            }
            Err(e) => {
                self.rec.disconnect();
                Err(RecorderError::Flush(e.to_string()))
            }
        }
    }
}

impl nekton_run::Recorder for RerunRecorder {
    fn sample(&mut self, engine: &Engine) -> Result<(), RecordError> {
        self.record(engine).map_err(boxed)?;
        if let Some(layouts) = self.layout.take() {
            blueprint::send(&self.rec, &layouts, self.follow.as_deref()).map_err(|e| boxed(e.into()))?;
        }
        Ok(())
    }

    /// A divergence as an error entry, an interruption as a warning, at the last step.
    fn event(&mut self, engine: &Engine, event: &RunEvent) -> Result<(), RecordError> {
        self.set_time(engine);
        let (text, level) = match event {
            RunEvent::Diverged(divergence) => (divergence.to_string(), "ERROR"),
            RunEvent::Interrupted => {
                (format!("run interrupted at t = {:.3} s (step {})", engine.time(), engine.steps()), "WARN")
            }
        };
        self.rec.log(paths::EVENTS, &TextLog::new(text).with_level(level)).map_err(|e| boxed(e.into()))
    }
}

fn boxed(error: RecorderError) -> RecordError {
    RecordError::Other(Box::new(error))
}
