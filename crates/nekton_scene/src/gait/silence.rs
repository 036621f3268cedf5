//! The gait fields that would leave a driven joint without motion, or cancel two
//! motions, each refused or warned at its field, as the scene's other fields are
//! (`docs/physics.md` section 7.14). They run on values the gait's own checks
//! (`check.rs`) have already passed: finite, in range, tables strictly increasing in time.
//!
//! A value is refused when no scene means it: it makes rows, a repeat or a change that the run
//! never plays, or two motions that undo each other, and the scene says something else would
//! happen. It is warned for (located like an error; `--deny-warnings` refuses it) when it is a
//! legitimate way to hold joints still, but one whose other fields then have no effect:
//!
//! | field | what | refused or warned |
//! |---|---|---|
//! | `tracks` | empty: every driven joint held at zero | refused |
//! | `tracks[i].joint` | a joint given a second track (tracks add, and can cancel) | refused |
//! | `tracks[i].rows` | a row before 0 s (the track plays from 0; `start` delays it) | refused |
//! | `tracks[i].period` | shorter than the rows (the rows after it never play) | refused |
//! | `tracks[i].cycles` | 0 with a period (the table never plays) | refused |
//! | `waves` (Serpenoid) | a whole multiple of the driven joints (amplitude `2 alpha_0 sin(K pi/n)` = 0) | refused |
//! | `changes[i].at` (Cpg) | the same time as the change before it (which never applies) | refused |
//! | `retract[i]` (Switch) | a link `deploy` names too (the retraction undoes it) | refused |
//! | `amplitude_deg` (PhaseLag, Rowing), `winding_deg` (Serpenoid) | 0: no joint moves | warned |
//! | `amplitude_deg` (Cpg) | 0, and no change raises it | warned |
//! | `amplitude`, `c1`, `c2` (BodyWave) | all 0: a flat body | warned |
//! | `weights` (PhaseLag) | 0 on every driven joint | warned |
//! | `tracks[i].scale`, `tracks[i].rows` | 0, or every angle 0: the track holds its joint at zero | warned |
//! | `tracks[i].period` | longer than the rows cover: the joint is held part of every cycle | warned |
//! | `tracks[i].cycles` | without a period (the track plays once) | warned |
//! | `mirror` (Rowing) | on a robot with one driven joint | warned |
//! | `from` (Switch) | replaced by the first step (`at + blend <= dt`) | warned |
//!
//! Not flagged, on purpose: a driven joint without a track, a weight of 0 on some joints, and the
//! joints off a body wave's spine are held at zero because the gait's rule says so (the sea-lion
//! scenes hold their necks so, `p003_combined` its head and tail joints, `p001` its pectoral
//! fins); a constant non-zero table is a pose (`servo_limits.ron`'s step). The envelopes cannot
//! silence a joint: `Lateral` is 1 and `EelLike` `i/(n + 2)` is above 0 on every joint, and a
//! body-wave envelope that is 0 at a point still bends the body there. What depends on the run's
//! length (a track's `start`, a switch's `at`, a `ramp` past the end) is not the gait's to judge:
//! `--duration` changes it.

use super::spec::{CpgChange, TrackSpec};
use crate::checker::Checker;
use crate::error::SceneError;
use ron::value::RawValue;
use serde::Deserialize;

/// A number as a message shows it, without the last bits of rounding (`1` for 0.9999999999999998).
fn shown(value: f64) -> f64 {
    (value * 1e9).round() / 1e9
}

/// A phase-lag wave's amplitude of 0, or weights of 0 on every driven joint, move no joint.
pub(super) fn phase_lag(
    c: &Checker<'_>,
    amplitude_deg: f64,
    weights: Option<&[f64]>,
    joints: usize,
    warnings: &mut Vec<SceneError>,
) {
    if amplitude_deg == 0.0 {
        let message = "is 0: the wave moves no joint (frequency and phase_lag_deg have no effect)";
        warnings.push(c.error("amplitude_deg", message));
    } else if let Some(weights) = weights
        && joints > 0
        && weights.len() >= joints
        && weights[..joints].iter().all(|&w| w == 0.0)
    {
        let message = "every driven joint's weight is 0: the wave moves no joint (amplitude_deg, frequency and \
                       phase_lag_deg have no effect)";
        warnings.push(c.error("weights", message));
    }
}

/// A serpenoid whose waves are a whole multiple of the driven joints has no amplitude (refused);
/// one with no winding angle moves no joint (warned).
pub(super) fn serpenoid(
    c: &Checker<'_>,
    winding_deg: f64,
    waves: f64,
    joints: usize,
    warnings: &mut Vec<SceneError>,
) -> Result<(), SceneError> {
    let per_joint = waves / joints as f64;
    if joints > 0 && per_joint.round() >= 1.0 && (per_joint - per_joint.round()).abs() < 1e-9 {
        return Err(c.error(
            "waves",
            format!(
                "{waves} waves on {joints} driven joints give every joint the amplitude 2 winding_deg sin(waves pi \
                 / joints) = 0, so no joint moves; give a number of waves that is not a multiple of {joints}"
            ),
        ));
    }
    if winding_deg == 0.0 {
        let message = "is 0: the curve moves no joint (waves and frequency have no effect)";
        warnings.push(c.error("winding_deg", message));
    }
    Ok(())
}

/// A body wave whose envelope is 0 everywhere leaves the body straight.
pub(super) fn body_wave(c: &Checker<'_>, (amplitude, c1, c2): (f64, f64, f64), warnings: &mut Vec<SceneError>) {
    if amplitude == 0.0 && c1 == 0.0 && c2 == 0.0 {
        let message = "amplitude, c1 and c2 are all 0: the envelope is 0 along the whole body, so the wave moves no \
                       joint (wavelength and frequency have no effect)";
        warnings.push(c.error("amplitude", message));
    }
}

/// A stroke of amplitude 0 moves no joint; `mirror` on a single joint has nothing to mirror.
pub(super) fn rowing(c: &Checker<'_>, amplitude_deg: f64, mirror: bool, joints: usize, warnings: &mut Vec<SceneError>) {
    if amplitude_deg == 0.0 {
        let message = "is 0: the stroke moves no joint (frequency and ratio have no effect)";
        warnings.push(c.error("amplitude_deg", message));
    }
    if mirror && joints == 1 {
        let message = "has no effect: the robot has one driven joint, and mirror turns every second one";
        warnings.push(c.error("mirror", message));
    }
}

/// Two changes at one time: the later replaces the earlier at once (refused). An amplitude of 0
/// that no change raises leaves the oscillators at rest (warned).
pub(super) fn cpg(
    c: &Checker<'_>,
    amplitude_deg: f64,
    changes: &[CpgChange],
    warnings: &mut Vec<SceneError>,
) -> Result<(), SceneError> {
    for (i, pair) in changes.windows(2).enumerate() {
        if pair[1].at == pair[0].at {
            return Err(c.error(
                &format!("changes[{}].at", i + 1),
                format!(
                    "{} s is also the time of changes[{i}]: the later change replaces it at once, so changes[{i}] \
                     is never applied",
                    pair[1].at
                ),
            ));
        }
    }
    if amplitude_deg == 0.0 && changes.iter().all(|change| change.amplitude_deg == 0.0) {
        let message = "is 0, and no change raises it: the oscillators stay at rest and move no joint";
        warnings.push(c.error("amplitude_deg", message));
    }
    Ok(())
}

/// A link both deployed and retracted does not move (refused); a `from` gait the switch replaces
/// by the first step has no effect (warned). `dt` is the scene's time step: the first step's
/// targets are for `t = dt`.
pub(super) fn switch(
    c: &Checker<'_>,
    (at, blend, dt): (f64, f64, f64),
    (deploy, retract): (&[String], &[String]),
    warnings: &mut Vec<SceneError>,
) -> Result<(), SceneError> {
    for (i, name) in retract.iter().enumerate() {
        if let Some(first) = deploy.iter().position(|d| d == name) {
            return Err(c.error(
                &format!("retract[{i}]"),
                format!(
                    "`{name}` is deploy[{first}] too: retracting a link the switch deploys undoes the deployment, \
                     and its fin never unfolds"
                ),
            ));
        }
    }
    if at + blend <= dt {
        warnings.push(c.error(
            "from",
            format!(
                "has no effect: the switch is complete by the first step (at {at} s plus blend {blend} s, within the \
                 {dt} s step), so only `to` drives the joints"
            ),
        ));
    }
    Ok(())
}

/// The tracks of `Tables(tracks: [..])` as written, for errors located at each track's fields.
#[derive(Deserialize)]
enum TablesText<'a> {
    Tables {
        #[serde(borrow)]
        tracks: Vec<&'a RawValue>,
    },
}

/// The rules of trajectory tables, on tracks whose joints, rows, periods and scales the table's
/// own checks passed. Errors and warnings are at the track's field (at the track when the file
/// leaves the field at its default).
pub(super) fn tables(c: &Checker<'_>, tracks: &[TrackSpec], warnings: &mut Vec<SceneError>) -> Result<(), SceneError> {
    if tracks.is_empty() {
        return Err(c.error(
            "tracks",
            "expected at least one track: a table gait without one holds every driven joint at zero",
        ));
    }
    let parsed: Result<TablesText<'_>, SceneError> = c.source.parse(c.raw);
    let written: Vec<&RawValue> = match parsed {
        Ok(TablesText::Tables { tracks }) => tracks,
        Err(_) => Vec::new(),
    };
    for i in 0..tracks.len() {
        let path = format!("{}.tracks[{i}]", c.path);
        let at = match written.get(i) {
            Some(&raw) => Checker::new(c.source, raw, path),
            None => Checker::new(c.source, c.raw, path),
        };
        check_track(&at, tracks, i, warnings)?;
    }
    Ok(())
}

/// Track `i` of `tracks`, with errors at `at` (the track's own checker).
fn check_track(
    at: &Checker<'_>,
    tracks: &[TrackSpec],
    i: usize,
    warnings: &mut Vec<SceneError>,
) -> Result<(), SceneError> {
    let track = &tracks[i];
    let joint = &track.joint;
    if let Some(first) = tracks[..i].iter().position(|t| t.joint == track.joint) {
        return Err(at.error(
            "joint",
            format!(
                "joint `{joint}` already has a track (tracks[{first}]): a joint takes one track (two would add, and \
                 could cancel); write their sum as one table"
            ),
        ));
    }
    let (Some(&(first_time, first_angle)), Some(&(last_time, last_angle))) = (track.rows.first(), track.rows.last())
    else {
        return Ok(());
    };
    if first_time < 0.0 {
        return Err(at.error(
            "rows",
            format!(
                "row 0 is at {first_time} s: a track plays its table from 0 s (its `start` delays it), so rows \
                 before 0 s are never reached"
            ),
        ));
    }
    match track.period {
        Some(period) if last_time > period => {
            return Err(at.error(
                "period",
                format!(
                    "{period} s is shorter than the table, whose rows run to {last_time} s: the rows after {period} s \
                     are never played"
                ),
            ));
        }
        Some(_) if track.cycles == Some(0) => {
            return Err(at.error(
                "cycles",
                "0 repeats play nothing: the joint would hold the table's last angle from the start; give at least \
                 1 (or leave cycles out to repeat for ever)",
            ));
        }
        Some(period) if first_time > 0.0 || last_time < period => {
            let held = shown(period - (last_time - first_time));
            let jump = if first_angle == last_angle {
                String::new()
            } else {
                format!(
                    ", and its target jumps from the last row's {last_angle} deg to the first row's {first_angle} deg \
                     at every repeat"
                )
            };
            warnings.push(at.error(
                "period",
                format!(
                    "the rows cover {first_time} s to {last_time} s of the {period} s period: joint `{joint}` is held \
                     still for {held} s of every cycle{jump}"
                ),
            ));
        }
        Some(_) => {}
        None if track.cycles.is_some() => {
            warnings.push(at.error("cycles", "has no effect: the track has no period, so it plays once"));
        }
        None => {}
    }
    if track.scale == 0.0 {
        warnings.push(at.error("scale", format!("is 0: the track holds joint `{joint}` at zero, as no track would")));
    } else if track.rows.iter().all(|row| row.1 == 0.0) {
        warnings.push(
            at.error("rows", format!("every angle is 0: the track holds joint `{joint}` at zero, as no track would")),
        );
    }
    Ok(())
}
