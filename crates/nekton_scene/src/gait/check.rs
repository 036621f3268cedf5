//! The checks of the built-in gaits, one function per gait, each turning a [`GaitSpec`] into the
//! engine's [`Gait`]. Errors are located at the gait's own fields (`robots[fish].gait.frequency`).
//! Then the rules of `silence.rs`: no field may leave a driven joint without motion, or cancel
//! two motions, without an error or a warning.

use super::silence;
use super::spec::{CpgChange, GaitSpec, TrackSpec};
use super::{GaitParser, ParsedGait};
use crate::checker::Checker;
use crate::error::SceneError;
use crate::specs::WaveSpec;
use nekton_core::{Gait, Track, rules};
use nekton_gait::{CpgParams, Envelope, Fitting, PhaseLagWave, RowingStroke, Serpenoid, Trajectory, TrajectoryError};
use ron::value::RawValue;

/// The ramp given, or one period by default.
fn ramp(c: &Checker<'_>, ramp: Option<f64>, frequency: f64) -> Result<f64, SceneError> {
    match ramp {
        Some(r) => c.non_negative("ramp", r),
        None => Ok(1.0 / frequency),
    }
}

impl GaitSpec<'_> {
    /// The checked gait, with what it asks of the robot and its warnings; a switch reads its two
    /// gaits through `parser`.
    pub(crate) fn check(self, c: &Checker<'_>, parser: &GaitParser<'_>) -> Result<ParsedGait, SceneError> {
        let plain = |gait| ParsedGait { gait, named_joints: None, deployment: None, warnings: Vec::new() };
        let joints = parser.driven.len();
        let mut warnings = Vec::new();
        let mut parsed = match self {
            GaitSpec::PhaseLag { amplitude_deg, frequency, phase_lag_deg, offset_deg, envelope, ramp, weights } => {
                let wave = phase_lag(c, amplitude_deg, frequency, phase_lag_deg, offset_deg, envelope, ramp)?;
                match weights {
                    Some(weights) => {
                        for w in &weights {
                            c.rule("weights", rules::bounded(*w, rules::MAX_COEFFICIENT, ""))?;
                        }
                        silence::phase_lag(c, amplitude_deg, Some(weights.as_slice()), joints, &mut warnings);
                        let named_joints = Some(weights.len());
                        let gait = Gait::Weighted(Box::new(wave), weights);
                        ParsedGait { gait, named_joints, deployment: None, warnings: Vec::new() }
                    }
                    None => {
                        silence::phase_lag(c, amplitude_deg, None, joints, &mut warnings);
                        plain(wave)
                    }
                }
            }
            GaitSpec::Tables { tracks } => {
                let gait = tables(c, &tracks, parser.driven)?;
                silence::tables(c, &tracks, &mut warnings)?;
                plain(gait)
            }
            GaitSpec::Cpg { frequency, amplitude_deg, phase_lag_deg, coupling, convergence, changes } => {
                let gait = cpg(c, frequency, amplitude_deg, phase_lag_deg, coupling, convergence, &changes)?;
                silence::cpg(c, amplitude_deg, &changes, &mut warnings)?;
                plain(gait)
            }
            GaitSpec::Switch { from, to, at, blend, deploy, retract } => {
                let lists = (deploy.as_slice(), retract.as_slice());
                let parsed = switch(c, parser, (from, to), (at, blend), lists)?;
                silence::switch(c, (at, blend, parser.dt), lists, &mut warnings)?;
                parsed
            }
            GaitSpec::BodyWave { amplitude, c1, c2, wavelength, frequency, fitting, ramp } => {
                let gait = body_wave(c, WaveSpec { amplitude, c1, c2, wavelength, frequency }, fitting, ramp)?;
                silence::body_wave(c, (amplitude, c1, c2), &mut warnings);
                plain(gait)
            }
            GaitSpec::Rowing { amplitude_deg, frequency, ratio, start_deg, mirror } => {
                let gait = rowing(c, amplitude_deg, frequency, ratio, start_deg, mirror)?;
                silence::rowing(c, amplitude_deg, mirror, joints, &mut warnings);
                plain(gait)
            }
            GaitSpec::Serpenoid { winding_deg, waves, frequency, offset_deg, ramp } => {
                let gait = serpenoid(c, winding_deg, waves, frequency, offset_deg, ramp)?;
                silence::serpenoid(c, winding_deg, waves, joints, &mut warnings)?;
                plain(gait)
            }
        };
        parsed.warnings.extend(warnings);
        Ok(parsed)
    }
}

fn phase_lag(
    c: &Checker<'_>,
    amplitude_deg: f64,
    frequency: f64,
    phase_lag_deg: f64,
    offset_deg: f64,
    envelope: Envelope,
    ramp_s: Option<f64>,
) -> Result<Gait, SceneError> {
    let frequency = c.positive("frequency", frequency)?;
    Ok(Gait::PhaseLag(PhaseLagWave {
        amplitude: c.angle_deg("amplitude_deg", amplitude_deg)?.to_radians(),
        frequency,
        phase_lag: c.angle_deg("phase_lag_deg", phase_lag_deg)?.to_radians(),
        offset: c.angle_deg("offset_deg", offset_deg)?.to_radians(),
        envelope,
        ramp: ramp(c, ramp_s, frequency)?,
    }))
}

/// Trajectory tables on named driven joints (the robot's servoed joints, in order).
fn tables(c: &Checker<'_>, tracks: &[TrackSpec], driven: &[String]) -> Result<Gait, SceneError> {
    let mut out = Vec::new();
    for (i, t) in tracks.iter().enumerate() {
        let key = format!("tracks[{i}]");
        let joint = driven.iter().position(|n| *n == t.joint).ok_or_else(|| {
            c.error(&key, format!("no servoed joint named `{}`; they are {}", t.joint, driven.join(", ")))
        })?;
        c.rule(&key, rules::count(t.rows.len(), 2, rules::MAX_TABLE_ROWS, "table rows"))?;
        for row in &t.rows {
            c.angle_deg(&key, row.1)?;
        }
        let rows: Vec<(f64, f64)> = t.rows.iter().map(|r| (r.0, r.1.to_radians())).collect();
        let trajectory = Trajectory::new(&rows).map_err(|e| {
            c.error(
                &key,
                match e {
                    TrajectoryError::TooShort => "expected at least two rows".to_owned(),
                    TrajectoryError::NotIncreasing(r) => format!(
                        "the table is not increasing in time at row {r} ({} s after {} s)",
                        t.rows[r].0,
                        t.rows[r - 1].0
                    ),
                    TrajectoryError::NotFinite(r) => format!("row {r} is not finite"),
                },
            )
        })?;
        let period = match t.period {
            Some(p) => Some(c.positive(&key, p)?),
            None => None,
        };
        out.push(Track {
            joint,
            trajectory,
            start: c.non_negative(&key, t.start)?,
            period,
            cycles: t.cycles,
            scale: c.rule(&key, rules::bounded(t.scale, rules::MAX_COEFFICIENT, ""))?,
        });
    }
    Ok(Gait::Tables(out))
}

fn cpg(
    c: &Checker<'_>,
    frequency: f64,
    amplitude_deg: f64,
    phase_lag_deg: f64,
    coupling: f64,
    convergence: f64,
    changes: &[CpgChange],
) -> Result<Gait, SceneError> {
    let params = |frequency: f64, amplitude_deg: f64| -> Result<CpgParams, SceneError> {
        Ok(CpgParams {
            frequency: c.positive("frequency", frequency)?,
            amplitude: 0.5 * c.angle_deg("amplitude_deg", amplitude_deg)?.to_radians(),
            lag: c.angle_deg("phase_lag_deg", phase_lag_deg)?.to_radians(),
            coupling: c.positive("coupling", coupling)?,
            convergence: c.positive("convergence", convergence)?,
        })
    };
    let mut timed = Vec::new();
    for change in changes {
        timed.push((c.non_negative("changes", change.at)?, params(change.frequency, change.amplitude_deg)?));
    }
    if timed.windows(2).any(|w| w[1].0 < w[0].0) {
        return Err(c.error("changes", "expected changes in time order"));
    }
    Ok(Gait::Cpg { params: params(frequency, amplitude_deg)?, changes: timed, state: None })
}

/// A switch between two gaits, each read as any gait (their warnings kept, `from`'s first); the
/// links it deploys and retracts.
fn switch(
    c: &Checker<'_>,
    parser: &GaitParser<'_>,
    (from, to): (&RawValue, &RawValue),
    (at, blend): (f64, f64),
    (deploy, retract): (&[String], &[String]),
) -> Result<ParsedGait, SceneError> {
    let before = parser.parse(from, format!("{}.from", c.path))?;
    let after = parser.parse(to, format!("{}.to", c.path))?;
    let (at, blend) = (c.non_negative("at", at)?, c.non_negative("blend", blend)?);
    let named_joints = match (before.named_joints, after.named_joints) {
        (Some(a), Some(b)) => Some(a.max(b)),
        (a, b) => a.or(b),
    };
    let deployment =
        (!deploy.is_empty() || !retract.is_empty()).then(|| (deploy.to_vec(), retract.to_vec(), at, blend));
    let mut warnings = before.warnings;
    warnings.extend(after.warnings);
    let gait = Gait::Switch { from: Box::new(before.gait), to: Box::new(after.gait), at, blend };
    Ok(ParsedGait { gait, named_joints, deployment, warnings })
}

fn body_wave(c: &Checker<'_>, wave: WaveSpec, fitting: Fitting, ramp_s: Option<f64>) -> Result<Gait, SceneError> {
    let wave = wave.check(c, "")?;
    Ok(Gait::BodyWave { wave, fitting, lengths: Vec::new(), ramp: ramp(c, ramp_s, wave.frequency)? })
}

fn rowing(
    c: &Checker<'_>,
    amplitude_deg: f64,
    frequency: f64,
    ratio: f64,
    start_deg: f64,
    mirror: bool,
) -> Result<Gait, SceneError> {
    let ratio = c
        .positive("ratio", ratio)
        .map_err(|_| c.error("ratio", format!("expected a power/recovery ratio R_F > 0, got {ratio}")))?;
    Ok(Gait::Rowing {
        stroke: RowingStroke {
            amplitude: c.angle_deg("amplitude_deg", amplitude_deg)?.to_radians(),
            frequency: c.positive("frequency", frequency)?,
            ratio,
            start: c.angle_deg("start_deg", start_deg)?.to_radians(),
        },
        mirror,
    })
}

fn serpenoid(
    c: &Checker<'_>,
    winding_deg: f64,
    waves: f64,
    frequency: f64,
    offset_deg: f64,
    ramp_s: Option<f64>,
) -> Result<Gait, SceneError> {
    let frequency = c.positive("frequency", frequency)?;
    Ok(Gait::Serpenoid(Serpenoid {
        winding: c.angle_deg("winding_deg", winding_deg)?.to_radians(),
        waves: c.positive("waves", waves)?,
        frequency,
        offset: c.angle_deg("offset_deg", offset_deg)?.to_radians(),
        ramp: ramp(c, ramp_s, frequency)?,
    }))
}
