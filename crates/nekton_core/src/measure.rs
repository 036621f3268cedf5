//! Metrics of a run (Measure set, `docs/physics.md` section 8).
//!
//! Per robot: the root's net displacement along its initial heading, path and top speed; for a
//! robot with a gait period, one [`CycleRecord`] per whole cycle after the settling time (surge and
//! heave distance, max and mean speed, final pitch and yaw, tail excursion across the heading,
//! joint work), from which the forward speed, Strouhal number and A/L follow. Per joint: power
//! `tau qd` and its positive and net work.

use crate::attitude::ContinuousAngles;
use crate::components::{JointState, LinkState, Robot};
use crate::towing::Carriage;
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Component, Entity, Query, Res};
use glam::DVec3;

/// How a robot's metrics are taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MetricSpec {
    /// Settling time before the first counted cycle, s.
    pub settling: f64,
    /// Gait period, s; `None` for a robot without a periodic gait (no cycles are counted).
    pub period: Option<f64>,
    /// Whether the robot swims by beating its tail, so that its summary has a Strouhal number
    /// and an A/L (`None`: as its gait says, [`crate::Gait::beats_tail`]).
    pub tail_beat: Option<bool>,
}

/// One whole gait cycle of a robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleRecord {
    /// Cycle number from 0 (the first after settling).
    pub index: usize,
    /// Start and end time, s.
    pub start: f64,
    /// End time, s.
    pub end: f64,
    /// Root displacement along the initial heading, m.
    pub surge: f64,
    /// Root displacement along world z, m.
    pub heave: f64,
    /// Highest root speed, m/s.
    pub max_speed: f64,
    /// Mean root speed (magnitude), m/s.
    pub mean_speed: f64,
    /// Root pitch at the end: the angle of its x axis above the horizontal, degrees (nose up > 0),
    /// continuous along the run (a body that loops reads past 90 and on to 360).
    pub final_pitch_deg: f64,
    /// Root yaw at the end relative to the initial heading, degrees (left > 0), continuous along
    /// the run (past 180, and not flipped when the body pitches past the vertical).
    pub final_yaw_deg: f64,
    /// Peak-to-peak excursion of the tail tip across the heading, m.
    pub tail_excursion: f64,
    /// Positive work of the robot's servos over the cycle, J.
    pub positive_work: f64,
    /// Net work of the robot's servos over the cycle, J.
    pub net_work: f64,
    /// Impulse of a towed robot's tow force over the cycle, N s (0 for a robot not towed).
    pub tow_impulse: f64,
    /// Highest rate of the root's pitch over the cycle (signed; from step to step), deg/s.
    pub max_pitch_rate_deg_s: f64,
    /// Mean rate of the root's pitch over the cycle, `(final - initial pitch) / period`, deg/s.
    pub mean_pitch_rate_deg_s: f64,
    /// The root's yaw rate of largest magnitude over the cycle, with its sign (from step to step;
    /// left > 0), deg/s.
    pub peak_yaw_rate_deg_s: f64,
    /// Mean rate of the root's yaw over the cycle, `(final - initial yaw) / period`, deg/s.
    pub mean_yaw_rate_deg_s: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct OpenCycle {
    start: f64,
    position: DVec3,
    tail_min: f64,
    tail_max: f64,
    max_speed: f64,
    speed_sum: f64,
    samples: u64,
    positive_work: f64,
    net_work: f64,
    tow_impulse: f64,
    /// The root's pitch and yaw at the start, degrees.
    pitch: f64,
    yaw: f64,
    max_pitch_rate: f64,
    peak_yaw_rate: f64,
}

impl OpenCycle {
    /// A cycle opening at `start` with the root at `position`, `pitch` and `yaw` (degrees), the
    /// tail at `lateral` across the heading, the root's `speed`, and the robot's work and tow
    /// impulse so far.
    fn new(
        start: f64,
        (position, pitch, yaw): (DVec3, f64, f64),
        lateral: f64,
        speed: f64,
        work: (f64, f64, f64),
    ) -> Self {
        Self {
            start,
            position,
            tail_min: lateral,
            tail_max: lateral,
            max_speed: speed,
            speed_sum: 0.0,
            samples: 0,
            positive_work: work.0,
            net_work: work.1,
            tow_impulse: work.2,
            pitch,
            yaw,
            max_pitch_rate: f64::NEG_INFINITY,
            peak_yaw_rate: 0.0,
        }
    }
}

/// Running metrics of a robot: on the robot's entity, updated every step.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct RobotMetrics {
    /// How they are taken.
    pub spec: MetricSpec,
    /// Root position at the start, m.
    pub start: DVec3,
    /// Forward: the root's initial x axis projected on the horizontal plane (unit), or the
    /// initial x axis itself if it points straight up or down.
    pub heading: DVec3,
    /// Across: world z cross heading (unit, to the left).
    pub across: DVec3,
    /// Root position now, m.
    pub position: DVec3,
    /// Length of the path the root travelled, m.
    pub path_length: f64,
    /// Highest root speed seen, m/s.
    pub max_speed: f64,
    /// The tail tip: a link and a point in its frame (the rest body's rearmost point).
    pub tail: (Entity, DVec3),
    /// Positive work of every servo of the robot so far, J.
    pub positive_work: f64,
    /// Net work of every servo of the robot so far, J.
    pub net_work: f64,
    /// Impulse of the tow force so far, N s: `Some` for a towed robot.
    pub tow_impulse: Option<f64>,
    /// Whole cycles after settling.
    pub cycles: Vec<CycleRecord>,
    /// The root's pitch (nose up) at the last step of a robot with a period (at the start, that
    /// of the initial heading), degrees, continuous along the run ([`ContinuousAngles`]: 120 deg
    /// past the vertical reads 120, not 60).
    pitch: f64,
    /// The root's yaw from the initial heading (left > 0) at the last step, degrees, continuous.
    yaw: f64,
    /// The root's Z-Y-X angles in the frame of the heading, the across axis and the vertical,
    /// continuous along the run.
    attitude: ContinuousAngles,
    open: Option<OpenCycle>,
}

/// Power and work of a joint's servo: on the joint's entity.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct JointMetrics {
    /// Power `tau qd` this step, W.
    pub power: f64,
    /// Integral of the positive part of the power, J.
    pub positive_work: f64,
    /// Integral of the power, J.
    pub net_work: f64,
}

impl RobotMetrics {
    /// Metrics of a robot starting at `start` facing `forward`, with its tail tip.
    #[must_use]
    pub fn start(start: DVec3, forward: DVec3, tail: (Entity, DVec3), spec: MetricSpec) -> Self {
        let horizontal = DVec3::new(forward.x, forward.y, 0.0);
        let heading = if horizontal.length() > 1e-9 { horizontal.normalize() } else { forward.normalize() };
        let across = DVec3::Z.cross(heading).try_normalize().unwrap_or(DVec3::Y);
        Self {
            spec,
            start,
            heading,
            across,
            position: start,
            path_length: 0.0,
            max_speed: 0.0,
            tail,
            positive_work: 0.0,
            net_work: 0.0,
            tow_impulse: None,
            cycles: Vec::new(),
            pitch: forward.normalize().z.clamp(-1.0, 1.0).asin().to_degrees(),
            yaw: 0.0,
            attitude: ContinuousAngles::new(),
            open: None,
        }
    }

    fn advance(&mut self, t: f64, dt: f64, root: &LinkState, tail: DVec3) {
        let position = root.position_f64();
        let speed = root.linear_velocity.as_dvec3().length();
        self.path_length += (position - self.position).length();
        self.position = position;
        self.max_speed = self.max_speed.max(speed);
        let Some(period) = self.spec.period else { return };
        // The attitude every step (settling too), continuous, and the pitch rate from step to
        // step: roll `atan2(y_z, z_z)`, pitch (nose up) `asin(x_z)`, yaw `atan2(x . across,
        // x . heading)` as the formulas give them, then the solution nearest the last step's.
        let rotation = root.rotation_f64();
        let (x_axis, y_axis, z_axis) = (rotation * DVec3::X, rotation * DVec3::Y, rotation * DVec3::Z);
        let [_, pitch, yaw] = self.attitude.next([
            y_axis.z.atan2(z_axis.z).to_degrees(),
            x_axis.z.clamp(-1.0, 1.0).asin().to_degrees(),
            x_axis.dot(self.across).atan2(x_axis.dot(self.heading)).to_degrees(),
        ]);
        let (pitch_before, pitch_rate) = (self.pitch, (pitch - self.pitch) / dt);
        let (yaw_before, yaw_rate) = (self.yaw, (yaw - self.yaw) / dt);
        self.pitch = pitch;
        self.yaw = yaw;
        if t + 0.5 * dt < self.spec.settling {
            return;
        }
        let lateral = (tail - self.start).dot(self.across);
        // Cycles run between the nominal times settling + k period; the first opens at the
        // settling time (at the start position when there is no settling).
        let (first_start, first_place) = if self.spec.settling < 0.5 * dt {
            (0.0, (self.start, pitch_before, yaw_before))
        } else {
            (t, (position, pitch, yaw))
        };
        let work = (self.positive_work, self.net_work, self.tow_impulse.unwrap_or(0.0));
        let open = self.open.get_or_insert(OpenCycle::new(first_start, first_place, lateral, speed, work));
        open.tail_min = open.tail_min.min(lateral);
        open.tail_max = open.tail_max.max(lateral);
        open.max_speed = open.max_speed.max(speed);
        if t > open.start {
            open.speed_sum += speed;
            open.samples += 1;
            open.max_pitch_rate = open.max_pitch_rate.max(pitch_rate);
            if yaw_rate.abs() > open.peak_yaw_rate.abs() {
                open.peak_yaw_rate = yaw_rate;
            }
        }
        if t + 0.5 * dt >= open.start + period {
            let end = open.start + period;
            let displacement = position - open.position;
            self.cycles.push(CycleRecord {
                index: self.cycles.len(),
                start: open.start,
                end,
                surge: displacement.dot(self.heading),
                heave: displacement.z,
                max_speed: open.max_speed,
                mean_speed: open.speed_sum / open.samples.max(1) as f64,
                final_pitch_deg: pitch,
                final_yaw_deg: yaw,
                tail_excursion: open.tail_max - open.tail_min,
                positive_work: self.positive_work - open.positive_work,
                net_work: self.net_work - open.net_work,
                tow_impulse: work.2 - open.tow_impulse,
                max_pitch_rate_deg_s: open.max_pitch_rate,
                mean_pitch_rate_deg_s: (pitch - open.pitch) / period,
                peak_yaw_rate_deg_s: open.peak_yaw_rate,
                mean_yaw_rate_deg_s: (yaw - open.yaw) / period,
            });
            self.open = Some(OpenCycle::new(end, (position, pitch, yaw), lateral, speed, work));
        }
    }
}

/// A robot's summary after a run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotSummary {
    /// Robot name.
    pub name: String,
    /// Morphology.
    pub morphology: String,
    /// Net displacement of the root projected on the initial heading, m.
    pub distance: f64,
    /// Forward speed U: mean over whole cycles after settling, or `distance / time` for a robot
    /// without a periodic gait (or before its first whole cycle), m/s.
    pub forward_speed: f64,
    /// Whole cycles counted in `forward_speed` (0: it is `distance / time`).
    pub cycles: usize,
    /// `U / L`, 1/s.
    pub body_lengths_per_second: f64,
    /// Strouhal number `f A_pp / U` over the counted cycles.
    pub strouhal: Option<f64>,
    /// `A_pp / L`, the tail's mean peak-to-peak excursion over the body length.
    pub amplitude_ratio: Option<f64>,
    /// Reynolds number `|U| L rho / mu` on the rest body length (`None` in an inviscid fluid).
    pub reynolds: Option<f64>,
    /// Stride length `U T / L`: body lengths travelled per gait cycle (`None` without a gait).
    pub stride_length: Option<f64>,
    /// Mean positive servo power over the counted cycles (or the run), W.
    pub mean_positive_power: f64,
    /// Positive servo work per metre travelled over the counted cycles (or the run), J/m.
    pub energy_per_metre: Option<f64>,
    /// Cost of transport `P+ / (m_dry g |U|)` with the dry mass and the standard `g` (a
    /// normalisation, not the scene's gravity): dimensionless (`None` when the robot does not
    /// move).
    pub cost_of_transport: Option<f64>,
    /// Length of the root's path, m.
    pub path_length: f64,
    /// Highest root speed, m/s.
    pub max_speed: f64,
    /// Rest body length, m.
    pub body_length: f64,
    /// A towed robot's mean tow force over the counted cycles (or the run), N: the carriage's
    /// force along the heading, positive when it pulls the robot forward (net drag), negative
    /// when it holds it back (net thrust). `None` for a robot not towed.
    pub tow_force: Option<f64>,
}

impl RobotMetrics {
    /// The summary after `time` seconds in `water`.
    #[must_use]
    pub fn summary(&self, robot: &Robot, time: f64, water: &Water) -> RobotSummary {
        let mut summary = RobotSummary::default();
        self.summary_into(robot, time, water, &mut summary);
        summary
    }

    /// [`Self::summary`] into `out`, whose names keep their capacity: once they have held the
    /// robot's names, it allocates nothing.
    pub fn summary_into(&self, robot: &Robot, time: f64, water: &Water, out: &mut RobotSummary) {
        let distance = (self.position - self.start).dot(self.heading);
        let n = self.cycles.len();
        let (forward_speed, span, work, travelled, tow_impulse) = if n > 0 {
            let span: f64 = self.cycles.iter().map(|c| c.end - c.start).sum();
            let surge: f64 = self.cycles.iter().map(|c| c.surge).sum();
            let work = self.cycles.iter().map(|c| c.positive_work).sum::<f64>();
            let tow = self.tow_impulse.map(|_| self.cycles.iter().map(|c| c.tow_impulse).sum::<f64>());
            (surge / span, span, work, surge, tow)
        } else {
            (if time > 0.0 { distance / time } else { 0.0 }, time, self.positive_work, distance, self.tow_impulse)
        };
        let beats_tail = self.spec.tail_beat != Some(false);
        let excursion =
            (n > 0 && beats_tail).then(|| self.cycles.iter().map(|c| c.tail_excursion).sum::<f64>() / n as f64);
        let strouhal = match (self.spec.period, excursion) {
            (Some(period), Some(a)) if forward_speed.abs() > 1e-12 => Some(a / (period * forward_speed)),
            _ => None,
        };
        let power = if span > 0.0 { work / span } else { 0.0 };
        let moving = forward_speed.abs() > 1e-9;
        out.name.clone_from(&robot.name);
        out.morphology.clone_from(&robot.morphology);
        *out = RobotSummary {
            name: std::mem::take(&mut out.name),
            morphology: std::mem::take(&mut out.morphology),
            distance,
            forward_speed,
            cycles: n,
            body_lengths_per_second: forward_speed / robot.body_length,
            strouhal,
            amplitude_ratio: excursion.map(|a| a / robot.body_length),
            reynolds: (water.viscosity > 0.0)
                .then(|| forward_speed.abs() * robot.body_length * water.density / water.viscosity),
            stride_length: self.spec.period.map(|period| forward_speed * period / robot.body_length),
            mean_positive_power: power,
            energy_per_metre: (travelled.abs() > 1e-9).then(|| work / travelled.abs()),
            cost_of_transport: (moving && robot.dry_mass > 0.0)
                .then(|| power / (robot.dry_mass * nekton_hydro::GRAVITY * forward_speed.abs())),
            path_length: self.path_length,
            max_speed: self.max_speed,
            body_length: robot.body_length,
            tow_force: tow_impulse.map(|impulse| if span > 0.0 { impulse / span } else { 0.0 }),
        };
    }
}

/// Measure, first: every servo's power and work.
pub fn accumulate_joint_work(clock: Res<SimClock>, mut joints: Query<(&JointState, &mut JointMetrics)>) {
    for (state, mut metrics) in &mut joints {
        let power = state.torque * state.rate;
        metrics.power = power;
        metrics.positive_work += power.max(0.0) * clock.dt;
        metrics.net_work += power * clock.dt;
    }
}

/// Measure: the root's position, path and top speed, the robot's servo work and tow impulse,
/// and its cycles.
pub fn accumulate_metrics(
    clock: Res<SimClock>,
    mut robots: Query<(&Robot, &mut RobotMetrics)>,
    links: Query<&LinkState>,
    joints: Query<&JointMetrics>,
    carriages: Query<&Carriage>,
) {
    let (t, dt) = (clock.time(), clock.dt);
    for (robot, mut metrics) in &mut robots {
        let Ok(root) = links.get(robot.root) else { continue };
        let (positive, net) = robot
            .joints
            .iter()
            .filter_map(|&j| joints.get(j).ok())
            .fold((0.0, 0.0), |(p, n), m| (p + m.positive_work, n + m.net_work));
        metrics.positive_work = positive;
        metrics.net_work = net;
        if let Ok(carriage) = carriages.get(robot.root) {
            metrics.tow_impulse = Some(metrics.tow_impulse.unwrap_or(0.0) + carriage.tow_force() * dt);
        }
        let (tail_link, tail_point) = metrics.tail;
        let tail =
            links.get(tail_link).map_or(root.position_f64(), |s| s.position_f64() + s.rotation_f64() * tail_point);
        metrics.advance(t, dt, root, tail);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    /// The root at `x` moving at 0.2 m/s along x.
    fn root(x: f64) -> LinkState {
        LinkState {
            position: Vec3::new(x as f32, 0.0, 0.0),
            linear_velocity: Vec3::new(0.2, 0.0, 0.0),
            ..LinkState::default()
        }
    }

    #[test]
    fn cycles_close_on_the_period_after_settling() {
        // dt = 0.125 s, settling 0.25 s, period 0.5 s; the root runs at 0.2 m/s along x and the
        // tail swings across as 0.01 sin(2 pi t / 0.5) m. Ten steps (to 1.25 s): the cycles open
        // at 0.25 s and close at 0.75 s and 1.25 s, each 0.1 m of surge at a mean 0.2 m/s, with
        // the tail's peak-to-peak 0.02 m (sampled at 0, -0.01, 0, 0.01, 0 in each); the summary's
        // U = 0.2 / 1.0 = 0.2 m/s and St = f A / U = 2 * 0.02 / 0.2 = 0.2.
        let entity = Entity::from_raw_u32(1).expect("an index");
        let spec = MetricSpec { settling: 0.25, period: Some(0.5), tail_beat: None };
        let mut metrics = RobotMetrics::start(DVec3::ZERO, DVec3::X, (entity, DVec3::ZERO), spec);
        let dt = 0.125;
        for k in 1..=10 {
            let t = f64::from(k) * dt;
            let tail = DVec3::new(0.2 * t, 0.01 * (std::f64::consts::TAU * t / 0.5).sin(), 0.0);
            metrics.advance(t, dt, &root(0.2 * t), tail);
        }
        let spans: Vec<(f64, f64)> = metrics.cycles.iter().map(|c| (c.start, c.end)).collect();
        assert_eq!(spans, [(0.25, 0.75), (0.75, 1.25)]);
        for c in &metrics.cycles {
            assert!((c.surge - 0.1).abs() < 1e-7, "{c:?}");
            assert!((c.mean_speed - 0.2).abs() < 1e-7, "{c:?}");
            assert!((c.tail_excursion - 0.02).abs() < 1e-12, "{c:?}");
        }
        let robot = Robot {
            name: "r".to_owned(),
            morphology: "test".to_owned(),
            root: entity,
            links: vec![entity],
            joints: Vec::new(),
            body_length: 0.5,
            dry_mass: 1.0,
            order: 0,
        };
        // 0.05 J of positive servo work in each cycle: P+ = 0.1 J / 1.0 s = 0.1 W, and with the
        // dry mass 1 kg, COT = 0.1 / (1.0 * 9.81 * 0.2) = 0.050968; in water of 1000 kg/m^3 and
        // 1e-3 Pa s, Re = 0.2 * 0.5 * 1000 / 1e-3 = 1.0e5; stride U T / L = 0.2 * 0.5 / 0.5 = 0.2.
        for c in &mut metrics.cycles {
            c.positive_work = 0.05;
        }
        let summary = metrics.summary(&robot, 1.25, &Water::default());
        assert!((summary.mean_positive_power - 0.1).abs() < 1e-12, "{summary:?}");
        assert!((summary.cost_of_transport.expect("it moves") - 0.050968).abs() < 1e-6, "{summary:?}");
        assert!((summary.reynolds.expect("a viscous fluid") - 1.0e5).abs() < 1e-1, "{summary:?}");
        assert!((summary.stride_length.expect("a period") - 0.2).abs() < 1e-7, "{summary:?}");
        let inviscid = Water { viscosity: 0.0, ..Water::default() };
        assert_eq!(metrics.summary(&robot, 1.25, &inviscid).reynolds, None, "no Re without viscosity");
        assert_eq!(summary.cycles, 2);
        assert!((summary.forward_speed - 0.2).abs() < 1e-7, "{summary:?}");
        assert!((summary.strouhal.expect("a period and a speed") - 0.2).abs() < 1e-6, "{summary:?}");
        assert!((summary.amplitude_ratio.expect("cycles") - 0.04).abs() < 1e-12, "0.02 / 0.5");
    }

    #[test]
    fn a_root_pitching_up_at_ten_degrees_a_second_has_that_rate_in_every_cycle() {
        // The root's nose rises at 10 deg/s (a rotation about -y of 10 t degrees: its x axis is
        // (cos, 0, sin) of the pitch); dt 0.05 s, no settling, period 0.5 s: each cycle's highest
        // rate from step to step and its mean rate (final - initial pitch) / period are 10 deg/s,
        // and the first cycle's final pitch is 5 deg.
        let entity = Entity::from_raw_u32(1).expect("an index");
        let spec = MetricSpec { settling: 0.0, period: Some(0.5), tail_beat: None };
        let mut metrics = RobotMetrics::start(DVec3::ZERO, DVec3::X, (entity, DVec3::ZERO), spec);
        let dt = 0.05;
        for k in 1..=20 {
            let t = f64::from(k) * dt;
            let pitch = (10.0 * t).to_radians();
            let state = LinkState { rotation: glam::Quat::from_rotation_y(-pitch as f32), ..root(0.2 * t) };
            metrics.advance(t, dt, &state, DVec3::ZERO);
        }
        assert_eq!(metrics.cycles.len(), 2);
        for c in &metrics.cycles {
            assert!((c.max_pitch_rate_deg_s - 10.0).abs() < 1e-3, "{c:?}");
            assert!((c.mean_pitch_rate_deg_s - 10.0).abs() < 1e-3, "{c:?}");
        }
        assert!((metrics.cycles[0].final_pitch_deg - 5.0).abs() < 1e-4, "{:?}", metrics.cycles[0]);
    }
}
