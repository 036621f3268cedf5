//! Systems of the Control set (gaits set joint targets, fins deploy) and the start of Actuate
//! (wrenches are cleared); the servos themselves are the bridge's (`bridge/servo.rs`).

use crate::components::{JointMotor, JointServo, JointTarget, Robot};
use crate::forces::{AddedMass, LinkWrench};
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, Entity, Local, Query, Res};
use nekton_gait::ramp::smoothstep;
use nekton_gait::{BodyWave, Cpg, CpgParams, Fitting, JointCommand, PhaseLagWave, RowingStroke, Serpenoid, fit};
use nekton_hydro::AddedMassMatrices;

/// A gait a plugin defines: joint commands as a function of time (and of its own state).
pub trait GaitLaw: Send + Sync + std::fmt::Debug {
    /// Its period, s, if it is periodic (metrics count cycles and settling in it).
    fn period(&self) -> Option<f64>;

    /// The commands of `joints` driven joints (numbered from the head in the robot's joint order)
    /// for time `t`; called once per step of `dt`, in time order.
    fn commands(&mut self, joints: usize, t: f64, dt: f64) -> Vec<JointCommand>;

    /// A copy (each engine built from a scene gets its own).
    fn clone_box(&self) -> Box<dyn GaitLaw>;
}

impl Clone for Box<dyn GaitLaw> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// A gait that drives a robot's servoed joints, numbered from the head in the robot's joint order.
#[derive(Clone, Debug)]
pub enum Gait {
    /// Phase-lag undulation.
    PhaseLag(PhaseLagWave),
    /// The serpenoid curve.
    Serpenoid(Serpenoid),
    /// A rowing stroke on every joint; with `mirror`, every second joint (the right fin of a
    /// pair) turns the other way.
    Rowing {
        /// The stroke.
        stroke: RowingStroke,
        /// Alternate the sign on every second joint.
        mirror: bool,
    },
    /// Lighthill's body wave fitted by rigid links at every instant, from the first joint
    /// backward (the head is not driven).
    BodyWave {
        /// The wave, `xi` from the first joint.
        wave: BodyWave,
        /// Curve or rigid-body fitting.
        fitting: Fitting,
        /// Lengths of the links behind the first joint, from joint to joint and to the tail tip, m
        /// (filled by the spawner from the rest layout when empty).
        lengths: Vec<f64>,
        /// Smooth start, s.
        ramp: f64,
    },
    /// A central pattern generator, with parameter changes at given times (each applied at the
    /// first step at or after its time; the oscillators make the change smooth).
    Cpg {
        /// Parameters from the start.
        params: CpgParams,
        /// `(time, parameters)` changes, in time order.
        changes: Vec<(f64, CpgParams)>,
        /// The oscillators (built at the first step for the robot's joint count).
        state: Option<Cpg>,
    },
    /// Trajectory tables on named joints (by their index among the driven joints); joints without
    /// a track are held at zero.
    Tables(Vec<Track>),
    /// Another gait with each joint's command scaled (a weight of 0 holds the joint straight;
    /// joints past the list keep weight 1).
    Weighted(Box<Gait>, Vec<f64>),
    /// A switch from one gait to another at time `at`, blended over `blend` seconds by the smooth
    /// step `s`: `q* = (1 - s) q*_from + s q*_to`, so that targets do not jump.
    Switch {
        /// The gait before.
        from: Box<Gait>,
        /// The gait after.
        to: Box<Gait>,
        /// Start of the blend, s.
        at: f64,
        /// Duration of the blend, s.
        blend: f64,
    },
    /// A plugin's gait.
    Custom(Box<dyn GaitLaw>),
}

impl Gait {
    /// The gait's period, s, if it is periodic (a switch: the period of the gait it switches to).
    #[must_use]
    pub fn period(&self) -> Option<f64> {
        match self {
            Gait::PhaseLag(wave) => Some(1.0 / wave.frequency),
            Gait::Serpenoid(curve) => Some(1.0 / curve.frequency),
            Gait::BodyWave { wave, .. } => Some(1.0 / wave.frequency),
            Gait::Rowing { stroke, .. } => Some(1.0 / stroke.frequency),
            Gait::Cpg { params, .. } => Some(1.0 / params.frequency),
            Gait::Weighted(gait, _) => gait.period(),
            Gait::Tables(tracks) => tracks.iter().find_map(|t| t.period),
            Gait::Switch { to, .. } => to.period(),
            Gait::Custom(law) => law.period(),
        }
    }

    /// Whether the gait numbers its joints along the body, from the head (a wave: phase lag,
    /// serpenoid, body wave, central pattern generator), so that their order matters.
    #[must_use]
    pub fn numbers_joints_along_the_body(&self) -> bool {
        match self {
            Gait::PhaseLag(_) | Gait::Serpenoid(_) | Gait::BodyWave { .. } | Gait::Cpg { .. } => true,
            Gait::Weighted(gait, _) => gait.numbers_joints_along_the_body(),
            Gait::Switch { from, to, .. } => from.numbers_joints_along_the_body() || to.numbers_joints_along_the_body(),
            Gait::Rowing { .. } | Gait::Tables(_) | Gait::Custom(_) => false,
        }
    }

    /// Whether the gait swims by beating the tail (a body wave: phase lag, serpenoid, body
    /// wave, central pattern generator; a switch: the gait it switches to), so that the
    /// tail-beat metrics (Strouhal number, A/L) mean something. A rowing stroke, tables and a
    /// plugin's gait do not (a scene says otherwise with `metrics.tail_beat`).
    #[must_use]
    pub fn beats_tail(&self) -> bool {
        match self {
            Gait::PhaseLag(_) | Gait::Serpenoid(_) | Gait::BodyWave { .. } | Gait::Cpg { .. } => true,
            Gait::Weighted(gait, _) => gait.beats_tail(),
            Gait::Switch { to, .. } => to.beats_tail(),
            Gait::Rowing { .. } | Gait::Tables(_) | Gait::Custom(_) => false,
        }
    }

    /// The shortest period among the gait's parts (a switch: of the gaits on both sides; tables:
    /// of every periodic track), s; `None` if no part is periodic.
    #[must_use]
    pub fn shortest_period(&self) -> Option<f64> {
        let shorter = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        match self {
            Gait::Weighted(gait, _) => gait.shortest_period(),
            Gait::Tables(tracks) => tracks.iter().filter_map(|t| t.period).reduce(f64::min),
            Gait::Switch { from, to, .. } => shorter(from.shortest_period(), to.shortest_period()),
            other => other.period(),
        }
    }

    /// The commands of `n` joints at time `t`; called once per step of `dt` (stateful gaits
    /// advance here).
    pub fn commands(&mut self, n: usize, t: f64, dt: f64) -> Vec<JointCommand> {
        let mut out = Vec::with_capacity(n);
        self.commands_into(n, t, dt, &mut out, &mut Vec::new());
        out
    }

    /// [`Gait::commands`] into `out` (cleared first), with `spare` buffers for a switch's second
    /// gait: both keep their capacity from step to step, so that the built-in gaits allocate
    /// nothing once they are running, except the CPG, the fitted body wave and plugins' gaits,
    /// whose laws return their own vectors.
    pub fn commands_into(
        &mut self,
        n: usize,
        t: f64,
        dt: f64,
        out: &mut Vec<JointCommand>,
        spare: &mut Vec<Vec<JointCommand>>,
    ) {
        out.clear();
        match self {
            Gait::PhaseLag(wave) => out.extend((0..n).map(|i| wave.command(i + 1, n, t))),
            Gait::Serpenoid(curve) => out.extend((0..n).map(|i| curve.command(i + 1, n, t))),
            Gait::Rowing { stroke, mirror } => out.extend((0..n).map(|i| {
                let c = stroke.command(t);
                if *mirror && i % 2 == 1 { JointCommand { angle: -c.angle, rate: -c.rate } } else { c }
            })),
            Gait::BodyWave { wave, fitting, lengths, ramp } => {
                out.extend(fitted_commands(wave, *fitting, lengths, *ramp, t));
                out.resize(n, JointCommand::default());
            }
            Gait::Cpg { params, changes, state } => {
                let cpg = state.get_or_insert_with(|| Cpg::new(n, *params));
                if let Some(&(_, next)) = changes.iter().rev().find(|(at, _)| *at <= t + 1e-12) {
                    cpg.params = next;
                }
                cpg.step(dt);
                out.extend(cpg.commands());
            }
            Gait::Tables(tracks) => {
                out.resize(n, JointCommand::default());
                for track in tracks.iter() {
                    if let Some(c) = out.get_mut(track.joint) {
                        let command = track.at(t);
                        c.angle += command.angle;
                        c.rate += command.rate;
                    }
                }
            }
            Gait::Weighted(gait, weights) => {
                gait.commands_into(n, t, dt, out, spare);
                for (i, c) in out.iter_mut().enumerate() {
                    let w = weights.get(i).copied().unwrap_or(1.0);
                    *c = JointCommand { angle: w * c.angle, rate: w * c.rate };
                }
            }
            Gait::Switch { from, to, at, blend } => {
                from.commands_into(n, t, dt, out, spare);
                let mut b = spare.pop().unwrap_or_default();
                to.commands_into(n, t, dt, &mut b, spare);
                let (s, ds) = if t < *at { (0.0, 0.0) } else { smoothstep(t - *at, *blend) };
                out.truncate(b.len());
                for (a, b) in out.iter_mut().zip(&b) {
                    *a = JointCommand {
                        angle: (1.0 - s) * a.angle + s * b.angle,
                        rate: (1.0 - s) * a.rate + s * b.rate + ds * (b.angle - a.angle),
                    };
                }
                spare.push(b);
            }
            Gait::Custom(law) => {
                out.extend(law.commands(n, t, dt));
                out.resize(n, JointCommand::default());
            }
        }
    }
}

/// One joint's trajectory table in a [`Gait::Tables`].
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Index of the joint among the robot's driven (servoed) joints.
    pub joint: usize,
    /// The table.
    pub trajectory: nekton_gait::Trajectory,
    /// When the table starts, s (before it, its first angle is held).
    pub start: f64,
    /// Repeat with this period, s (`None`: play once and hold the last angle).
    pub period: Option<f64>,
    /// Repeat this many times at most, then hold (`None`: forever).
    pub cycles: Option<u32>,
    /// Factor on angle and rate (-1 mirrors a left-right pair).
    pub scale: f64,
}

impl Track {
    /// The command at time `t`.
    #[must_use]
    pub fn at(&self, t: f64) -> JointCommand {
        let local = (t - self.start).max(0.0);
        let local = match self.period {
            Some(p) => {
                let k = (local / p).floor();
                if self.cycles.is_some_and(|c| k >= c as f64) { p } else { local - k * p }
            }
            None => local,
        };
        let c = self.trajectory.at(local);
        JointCommand { angle: self.scale * c.angle, rate: if t < self.start { 0.0 } else { self.scale * c.rate } }
    }
}

/// The gait of a robot: on the robot's entity.
#[derive(Component, Clone, Debug)]
pub struct RobotGait(pub Gait);

/// Control: every robot's gait writes the targets of its servoed joints (numbered from the head in
/// the robot's joint order) for the end of this step, `t + dt`, where the implicit servo
/// evaluates its spring and damping.
pub fn drive_gaits(
    clock: Res<SimClock>,
    mut robots: Query<(&Robot, &mut RobotGait)>,
    mut targets: Query<(&mut JointTarget, Option<&JointMotor>), bevy_ecs::query::With<JointServo>>,
    mut buffers: Local<GaitBuffers>,
) {
    let t = clock.time() + clock.dt;
    let GaitBuffers { driven, commands, spare } = &mut *buffers;
    for (robot, mut gait) in &mut robots {
        driven.clear();
        driven.extend(robot.joints.iter().copied().filter(|e| targets.contains(*e)));
        gait.0.commands_into(driven.len(), t, clock.dt, commands, spare);
        for (&entity, command) in driven.iter().zip(commands.iter()) {
            let Ok((mut target, motor)) = targets.get_mut(entity) else { continue };
            match motor {
                // A torque motor's command is its control: the torque is `gear clamp(u)`, held
                // at the servo's zero stiffness and zero target rate (its damping is passive).
                Some(JointMotor(motor)) => {
                    *target = JointTarget { angle: 0.0, rate: 0.0, torque: motor.torque(command.angle) }
                }
                None => {
                    target.angle = command.angle;
                    target.rate = command.rate;
                }
            }
        }
    }
}

/// [`drive_gaits`]'s buffers, kept from step to step.
#[derive(Default)]
pub struct GaitBuffers {
    driven: Vec<Entity>,
    commands: Vec<JointCommand>,
    spare: Vec<Vec<JointCommand>>,
}

/// The fitted joint angles at `t` and their rates (a central difference over a thousandth of
/// the period), times the smooth start.
fn fitted_commands(wave: &BodyWave, fitting: Fitting, lengths: &[f64], ramp: f64, t: f64) -> Vec<JointCommand> {
    let h = 1e-3 / wave.frequency;
    let (now, before, after) =
        (fit(wave, lengths, fitting, t), fit(wave, lengths, fitting, t - h), fit(wave, lengths, fitting, t + h));
    let (s, ds) = smoothstep(t, ramp);
    now.angles
        .iter()
        .zip(before.angles.iter().zip(&after.angles))
        .map(|(&a, (&b, &c))| JointCommand { angle: s * a, rate: s * (c - b) / (2.0 * h) + ds * a })
        .collect()
}

/// How far a deployable link's fin is out (0 retracted, 1 deployed): it scales the link's fin and
/// trailing-edge forces, and blends its added mass between the retracted and the deployed one
/// ([`Retractable`]). Its drag laws (the body's) and its mass properties (a folded fin is still
/// there) stay as they are.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Deployable {
    /// The factor at the start of the step, in [0, 1].
    pub factor: f64,
    /// The factor at the end of the step (the implicit added mass takes the fluid impulse at the
    /// end of the step with it).
    pub next: f64,
}

/// The two added masses of a link whose fin deploys: its [`AddedMass`] is
/// `retracted + f (deployed - retracted)` at the deployment factor `f`.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Retractable {
    /// With the fin folded.
    pub retracted: AddedMassMatrices,
    /// With the fin out.
    pub deployed: AddedMassMatrices,
}

/// A timed deployment (or retraction) of links' force models, on the robot's entity: the factor
/// follows the smooth step from `at` over `blend` seconds.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Deployment {
    /// Links deployed (factor 0 -> 1).
    pub deploy: Vec<Entity>,
    /// Links retracted (factor 1 -> 0).
    pub retract: Vec<Entity>,
    /// Start, s.
    pub at: f64,
    /// Duration, s.
    pub blend: f64,
}

impl Deployment {
    /// How far its deploying links are out at time `t` (its retracting links: 1 minus that).
    #[must_use]
    pub fn progress(&self, t: f64) -> f64 {
        if t < self.at { 0.0 } else { smoothstep(t - self.at, self.blend).0 }
    }
}

/// Control: deployable links follow their robot's deployment, and a retractable link's added mass
/// follows its factor.
pub fn deploy_links(
    clock: Res<SimClock>,
    robots: Query<&Deployment>,
    mut links: Query<(&mut Deployable, Option<&Retractable>, Option<&mut AddedMass>)>,
) {
    let t = clock.time();
    for deployment in &robots {
        let (now, next) = (deployment.progress(t), deployment.progress(t + clock.dt));
        let out = deployment.deploy.iter().map(|&e| (e, now, next));
        let back = deployment.retract.iter().map(|&e| (e, 1.0 - now, 1.0 - next));
        for (e, factor, next) in out.chain(back) {
            let Ok((mut d, retractable, added)) = links.get_mut(e) else { continue };
            *d = Deployable { factor, next };
            if let (Some(r), Some(mut added)) = (retractable, added) {
                added.matrices = r.retracted.blend(&r.deployed, factor);
            }
        }
    }
}

/// Actuate, first: every link's wrench accumulator starts the step empty.
pub fn clear_wrenches(mut wrenches: Query<&mut LinkWrench>) {
    for mut wrench in &mut wrenches {
        wrench.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every joint held at one angle.
    #[derive(Clone, Debug)]
    struct Hold(f64);

    impl GaitLaw for Hold {
        fn period(&self) -> Option<f64> {
            Some(2.0)
        }

        fn commands(&mut self, joints: usize, _t: f64, _dt: f64) -> Vec<JointCommand> {
            vec![JointCommand { angle: self.0, rate: 0.0 }; joints]
        }

        fn clone_box(&self) -> Box<dyn GaitLaw> {
            Box::new(self.clone())
        }
    }

    #[test]
    fn a_switch_blends_its_gaits_by_the_smooth_step_without_a_jump() {
        // From 0.1 rad to 0.3 rad, starting at 1 s, over 0.5 s: halfway (1.25 s) the smooth step
        // is 0.5 and rises at 6 u (1 - u) / T = 1.5 / 0.5 = 3 per second, so the target is 0.2 rad
        // moving at 3 * (0.3 - 0.1) = 0.6 rad/s; before and after, each gait as it is.
        let mut gait = Gait::Switch {
            from: Box::new(Gait::Custom(Box::new(Hold(0.1)))),
            to: Box::new(Gait::Custom(Box::new(Hold(0.3)))),
            at: 1.0,
            blend: 0.5,
        };
        let at = |gait: &mut Gait, t: f64| gait.commands(2, t, 1e-3)[1];
        assert_eq!(at(&mut gait, 0.9), JointCommand { angle: 0.1, rate: 0.0 });
        let mid = at(&mut gait, 1.25);
        assert!((mid.angle - 0.2).abs() < 1e-15 && (mid.rate - 0.6).abs() < 1e-14, "{mid:?}");
        assert_eq!(at(&mut gait, 1.5), JointCommand { angle: 0.3, rate: 0.0 });
        // Continuous at both ends of the blend: a step of 1 us moves the target by 1e-6 at most.
        for t in [1.0, 1.5] {
            let (before, after) = (at(&mut gait, t - 1e-6), at(&mut gait, t + 1e-6));
            assert!((after.angle - before.angle).abs() < 1e-6, "jump at {t}: {before:?} -> {after:?}");
        }
        assert_eq!(gait.period(), Some(2.0), "a switch's period is the gait it switches to");
    }

    #[test]
    fn weights_scale_each_joint_and_leave_the_rest() {
        let mut gait = Gait::Weighted(Box::new(Gait::Custom(Box::new(Hold(0.2)))), vec![0.0, 0.5]);
        let angles: Vec<f64> = gait.commands(3, 0.0, 1e-3).iter().map(|c| c.angle).collect();
        assert_eq!(angles, [0.0, 0.1, 0.2]);
    }
}
