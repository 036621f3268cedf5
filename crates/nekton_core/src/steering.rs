//! What a front end (a script, a learning loop, a GUI) holds on a robot between steps: a joint's
//! target or feed-forward torque in place of what the gait and the controllers ask (a component
//! the front end inserts, applied every step until it takes it away; a held load is the applied
//! model's, `forces/models/applied.rs`), and a gait's parameters. A held load is the applied model's (`forces/models/applied.rs`).

use crate::components::{JointTarget, Robot};
use crate::control::{Gait, RobotGait};
use crate::engine::Engine;
use crate::measure::{RobotMetrics, RobotSummary};
use crate::validate::{Problem, rules};
use crate::water::Water;
use bevy_ecs::prelude::{Component, Entity, Query};

/// A command held on a servoed joint (on the joint's entity): it replaces the target angle and
/// rate, the feed-forward torque, or both, that the gait and the controllers wrote for this
/// step. The servo then acts on it as on any target (its gains, its torque limit); a servo of
/// zero stiffness and damping turns a held torque into a direct joint torque, clamped at its
/// `max_torque`.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct HeldCommand {
    /// Target angle, rad, and rate, rad/s (`None`: the gait's).
    pub target: Option<(f64, f64)>,
    /// Feed-forward torque, N m (`None`: the controller's, or none).
    pub torque: Option<f64>,
}

/// Actuate, first: every held command over what the gait and the controllers wrote.
pub(crate) fn apply_held_commands(mut joints: Query<(&HeldCommand, &mut JointTarget)>) {
    for (held, mut target) in &mut joints {
        if let Some((angle, rate)) = held.target {
            target.angle = angle;
            target.rate = rate;
        }
        if let Some(torque) = held.torque {
            target.torque = torque;
        }
    }
}

/// A gait's parameter that a front end may change between steps ([`Gait::set`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GaitParameter {
    /// The frequency, Hz, of every part of the gait that has one (an undulation, the serpenoid,
    /// a body wave, a rowing stroke, a central pattern generator).
    Frequency,
    /// The amplitude of every part that has one: an undulation's, a rowing stroke's, a central
    /// pattern generator's, rad; the serpenoid's winding angle, rad; a body wave's, m.
    Amplitude,
}

impl GaitParameter {
    /// The parameter's name, as a scene writes it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            GaitParameter::Frequency => "frequency",
            GaitParameter::Amplitude => "amplitude",
        }
    }
}

impl Gait {
    /// Sets `parameter` to `value` on every part of the gait that has it (both sides of a
    /// switch, the gait under weights), and says how many parts took it (0: the gait has none,
    /// as tables and a plugin's gait have none). The gait is a function of time, so a new
    /// frequency moves its phase `2 pi f t` at once; the run's metrics keep counting cycles of
    /// the scene's period.
    ///
    /// # Errors
    /// A frequency that is not positive or has fewer than 4 steps of `dt` a period, an amplitude
    /// beyond a full turn (a body wave's: beyond the largest coordinate).
    pub fn set(&mut self, parameter: GaitParameter, value: f64, dt: f64) -> Result<usize, Problem> {
        match parameter {
            GaitParameter::Frequency => {
                rules::bounded_positive(value, 1.0 / (4.0 * dt), "Hz")?;
            }
            GaitParameter::Amplitude => {
                let max = if self.has_body_wave() { rules::MAX_COORDINATE } else { rules::MAX_ANGLE_DEG.to_radians() };
                rules::bounded(value, max, if self.has_body_wave() { "m" } else { "rad" })?;
            }
        }
        Ok(self.set_parts(parameter, value))
    }

    /// Whether a part of the gait is a body wave (whose amplitude is a length).
    fn has_body_wave(&self) -> bool {
        match self {
            Gait::BodyWave { .. } => true,
            Gait::Weighted(gait, _) => gait.has_body_wave(),
            Gait::Switch { from, to, .. } => from.has_body_wave() || to.has_body_wave(),
            _ => false,
        }
    }

    fn set_parts(&mut self, parameter: GaitParameter, value: f64) -> usize {
        let frequency = parameter == GaitParameter::Frequency;
        let field = |f: &mut f64, a: &mut f64| {
            *(if frequency { f } else { a }) = value;
            1
        };
        match self {
            Gait::PhaseLag(w) => field(&mut w.frequency, &mut w.amplitude),
            Gait::Serpenoid(c) => field(&mut c.frequency, &mut c.winding),
            Gait::BodyWave { wave, .. } => field(&mut wave.frequency, &mut wave.amplitude),
            Gait::Rowing { stroke, .. } => field(&mut stroke.frequency, &mut stroke.amplitude),
            Gait::Cpg { params, changes, state } => {
                for p in std::iter::once(params)
                    .chain(changes.iter_mut().map(|(_, p)| p))
                    .chain(state.as_mut().map(|s| &mut s.params))
                {
                    field(&mut p.frequency, &mut p.amplitude);
                }
                1
            }
            Gait::Weighted(gait, _) => gait.set_parts(parameter, value),
            Gait::Switch { from, to, .. } => from.set_parts(parameter, value) + to.set_parts(parameter, value),
            Gait::Tables(_) | Gait::Custom(_) => 0,
        }
    }
}

impl Engine {
    /// The summary so far of the robot whose entity is `robot` into `out` (its names keep their
    /// capacity, so that once they have held the robot's it allocates nothing); `false` when
    /// `robot` is not a robot of this engine.
    pub fn summary_into(&self, robot: Entity, out: &mut RobotSummary) -> bool {
        let world = self.world();
        let (Some(r), Some(metrics)) = (world.get::<Robot>(robot), world.get::<RobotMetrics>(robot)) else {
            return false;
        };
        metrics.summary_into(r, self.time(), world.resource::<Water>(), out);
        true
    }

    /// The gait of the robot whose entity is `robot`, to change between steps ([`Gait::set`]).
    pub fn gait_mut(&mut self, robot: Entity) -> Option<&mut Gait> {
        self.world_mut().get_mut::<RobotGait>(robot).map(|g| &mut g.into_inner().0)
    }
}
