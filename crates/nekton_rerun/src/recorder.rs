//! The recorder: reads the engine's components at the sampled steps and logs them.

use crate::{RecorderError, blueprint, paths, shapes};
use bevy_ecs::prelude::{Entity, World};
use nekton_core::{
    Deployment, Divergence, Engine, Fin, ForceModel, Gait, Joint, JointMetrics, JointState, JointTarget, Link,
    LinkState, LinkWrench, PoolSpec, Robot, RobotGait, RobotMetrics, Water,
};
use rerun::{
    Arrows3D, Color, LineStrips3D, Quaternion, RecordingStream, Scalars, TextLog, Transform3D, ViewCoordinates,
};
use std::collections::VecDeque;

/// How many samples of a robot's head the trail keeps.
pub const TRAIL_SAMPLES: usize = 300;

/// Force models drawn as arrows (servo torques and prescribed loads have none to draw).
const ARROW_MODELS: [ForceModel; 7] = [
    ForceModel::Weight,
    ForceModel::Buoyancy,
    ForceModel::Drag,
    ForceModel::AddedMass,
    ForceModel::Reactive,
    ForceModel::Fin,
    ForceModel::Fluid,
];

/// One colour per robot, in spawn order (cycled).
const PALETTE: [[u8; 3]; 7] =
    [[230, 120, 40], [60, 150, 220], [90, 190, 90], [200, 80, 160], [220, 200, 60], [130, 110, 220], [60, 200, 190]];

struct LinkEntry {
    entity: Entity,
    name: String,
    /// Which of [`ARROW_MODELS`] have acted on this link so far: only those are drawn.
    active: [bool; ARROW_MODELS.len()],
}

struct JointEntry {
    entity: Entity,
    name: String,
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
    /// Metres of arrow per newton: one body length for the robot's dry weight.
    arrow_scale: f64,
    trail: VecDeque<[f32; 3]>,
}

/// The run summary's metrics so far, and the cycles completed since the last sample.
fn log_metrics(
    rec: &RecordingStream,
    robot: &mut RobotEntry,
    metrics: &RobotMetrics,
    time: f64,
) -> Result<(), RecorderError> {
    let summary = metrics.summary(&robot.robot, time);
    if summary.cycles > 0 {
        rec.log(paths::plot(&robot.name, "metrics/U"), &Scalars::single(summary.forward_speed))?;
    }
    for (what, value) in [("St", summary.strouhal), ("A_L", summary.amplitude_ratio)] {
        if let Some(value) = value {
            rec.log(paths::plot(&robot.name, &format!("metrics/{what}")), &Scalars::single(value))?;
        }
    }
    for cycle in &metrics.cycles[robot.cycles_logged.min(metrics.cycles.len())..] {
        for (what, value) in
            [("mean_speed", cycle.mean_speed), ("surge", cycle.surge), ("positive_work", cycle.positive_work)]
        {
            rec.log(paths::plot(&robot.name, &format!("cycle/{what}")), &Scalars::single(value))?;
        }
    }
    robot.cycles_logged = metrics.cycles.len();
    Ok(())
}

/// Records a run for the Rerun viewer (see the crate documentation for the entity paths).
pub struct Recorder {
    rec: RecordingStream,
    robots: Vec<RobotEntry>,
}

fn robots_in_order(world: &World) -> Vec<(Entity, Robot)> {
    let mut robots: Vec<(Entity, Robot)> = world
        .try_query::<(Entity, &Robot)>()
        .map(|mut q| q.iter(world).map(|(e, r)| (e, r.clone())).collect())
        .unwrap_or_default();
    robots.sort_by_key(|(_, r)| r.order);
    robots
}

/// The timed events of a robot's gait switch and deployment, latest first.
fn milestones(world: &World, entity: Entity, robot: &Robot) -> Vec<(f64, String)> {
    let link_names = |links: &[Entity]| -> String {
        links.iter().filter_map(|&l| world.get::<Link>(l).map(|l| l.name.clone())).collect::<Vec<_>>().join(", ")
    };
    let mut events = Vec::new();
    if let Some(RobotGait(Gait::Switch { at, blend, .. })) = world.get::<RobotGait>(entity) {
        events.push((*at, format!("{}: gait switch starts (blend over {blend} s)", robot.name)));
        events.push((at + blend, format!("{}: gait switch complete", robot.name)));
    }
    if let Some(d) = world.get::<Deployment>(entity) {
        if !d.deploy.is_empty() {
            events.push((d.at, format!("{}: deploying {} over {} s", robot.name, link_names(&d.deploy), d.blend)));
        }
        if !d.retract.is_empty() {
            events.push((d.at, format!("{}: retracting {} over {} s", robot.name, link_names(&d.retract), d.blend)));
        }
    }
    events.sort_by(|a, b| b.0.total_cmp(&a.0));
    events
}

impl Recorder {
    /// Starts a recording of `engine`'s scene: logs the static geometry (pool, link shapes), the
    /// viewer layout and a first text entry, then samples the current step.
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
                links.push(LinkEntry { entity, name: link.name.clone(), active: [false; ARROW_MODELS.len()] });
            }
            let joints = robot
                .joints
                .iter()
                .filter_map(|&entity| {
                    let joint = world.get::<Joint>(entity)?;
                    Some(JointEntry { entity, name: joint.name.clone(), saturated: false })
                })
                .collect();
            let weight = robot.dry_mass * gravity;
            robots.push(RobotEntry {
                name: robot.name.clone(),
                entity,
                milestones: milestones(world, entity, &robot),
                cycles_logged: 0,
                root: robot.root,
                links,
                joints,
                arrow_scale: if weight > 0.0 { robot.body_length / weight } else { 1.0 },
                trail: VecDeque::with_capacity(TRAIL_SAMPLES),
                robot,
            });
        }
        let names: Vec<String> = robots.iter().map(|r| r.name.clone()).collect();
        blueprint::send(&rec, &names)?;
        let mut recorder = Self { rec, robots };
        recorder.set_time(engine);
        recorder.rec.log(
            paths::EVENTS,
            &TextLog::new(format!("{scene}: {} robots, dt = {} s", names.len(), engine.dt())).with_level("INFO"),
        )?;
        recorder.record(engine)?;
        Ok(recorder)
    }

    fn set_time(&self, engine: &Engine) {
        self.rec.set_time_sequence(paths::TIMELINE_STEP, engine.steps() as i64);
        self.rec.set_duration_secs(paths::TIMELINE_TIME, engine.time());
    }

    /// Samples the engine's current step: link poses, force arrows, head trails, scalars, and a
    /// text entry for every joint that reached its torque limit since the last sample.
    ///
    /// # Errors
    /// The SDK's error if logging fails.
    pub fn record(&mut self, engine: &Engine) -> Result<(), RecorderError> {
        self.set_time(engine);
        let world = engine.world();
        for robot in &mut self.robots {
            for link in &mut robot.links {
                let Some(state) = world.get::<LinkState>(link.entity) else { continue };
                self.rec.log(
                    paths::link(&robot.name, &link.name),
                    &Transform3D::from_translation_rotation(
                        state.position.to_array(),
                        Quaternion::from_xyzw(state.rotation.to_array()),
                    ),
                )?;
                let wrench = world.get::<LinkWrench>(link.entity).copied().unwrap_or_default();
                let to_link = state.rotation_f64().inverse();
                for (k, model) in ARROW_MODELS.into_iter().enumerate() {
                    let force = wrench.of(model).force;
                    link.active[k] |= force != glam::DVec3::ZERO;
                    if link.active[k] {
                        let arrow = (to_link * force * robot.arrow_scale).as_vec3();
                        self.rec.log(
                            paths::force(&robot.name, &link.name, model.name()),
                            &Arrows3D::from_vectors([arrow.to_array()]),
                        )?;
                    }
                }
            }
            let Some(root) = world.get::<LinkState>(robot.root) else { continue };
            if robot.trail.len() == TRAIL_SAMPLES {
                robot.trail.pop_front();
            }
            robot.trail.push_back(root.position.to_array());
            self.rec.log(
                paths::trail(&robot.name),
                &LineStrips3D::new([robot.trail.iter().copied().collect::<Vec<_>>()]),
            )?;
            self.rec
                .log(paths::plot(&robot.name, "speed"), &Scalars::single(f64::from(root.linear_velocity.length())))?;
            let mut power = 0.0;
            for joint in &mut robot.joints {
                let state = world.get::<JointState>(joint.entity).copied().unwrap_or_default();
                let target = world.get::<JointTarget>(joint.entity).copied().unwrap_or_default();
                power += world.get::<JointMetrics>(joint.entity).map_or(0.0, |m| m.power);
                for (what, value) in [("angle", state.angle), ("target", target.angle), ("torque", state.torque)] {
                    self.rec.log(paths::joint_plot(&robot.name, &joint.name, what), &Scalars::single(value))?;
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
            self.rec.log(paths::plot(&robot.name, "power"), &Scalars::single(power))?;
            while robot.milestones.last().is_some_and(|(at, _)| *at <= engine.time()) {
                let (_, text) = robot.milestones.pop().expect("checked");
                self.rec.log(paths::EVENTS, &TextLog::new(text).with_level("INFO"))?;
            }
            if let Some(metrics) = world.get::<RobotMetrics>(robot.entity) {
                log_metrics(&self.rec, robot, metrics, engine.time())?;
            }
        }
        Ok(())
    }

    /// Logs a divergence as an error entry at the step it happened (after sampling that step).
    ///
    /// # Errors
    /// The SDK's error if logging fails.
    pub fn divergence(&mut self, engine: &Engine, divergence: &Divergence) -> Result<(), RecorderError> {
        self.record(engine)?;
        self.rec.log(paths::EVENTS, &TextLog::new(divergence.to_string()).with_level("ERROR"))?;
        Ok(())
    }

    /// Flushes everything to the sink and closes it.
    ///
    /// # Errors
    /// The sink's error if the data could not be written.
    pub fn finish(self) -> Result<(), RecorderError> {
        self.rec.flush_blocking().map_err(|e| RecorderError::Flush(e.to_string()))?;
        self.rec.disconnect();
        Ok(())
    }
}
