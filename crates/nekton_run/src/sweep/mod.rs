//! Parameter sweeps: a scene run at every point of a grid (or a zip) of values set by path
//! (`nekton_scene::assign`), in-process and in parallel, one engine per point on rayon's workers
//! (a world steps on one thread, so the points spread over the cores without oversubscribing
//! them). [`folder`] is a sweep's folder: its record and its results, appended point by point, so
//! that a rerun resumes where it stopped.

pub mod folder;

use crate::Simulation;
use nekton_core::RobotSummary;
use nekton_scene::{Assignment, LoadedScene, Registry, SceneError, SceneSource, load_source_with};
use rayon::prelude::*;
use std::path::PathBuf;
use std::str::FromStr;
use std::time::Instant;
use thiserror::Error;

/// Most points of one sweep: a sweep of more is a script's job (or a cluster's).
pub const MAX_SWEEP_POINTS: usize = 100_000;

/// Most shards of one sweep (Slurm's default `MaxArraySize` is 1001; a cluster may allow more).
pub const MAX_SHARDS: usize = 10_000;

/// One of `count` disjoint slices of a sweep's points, `index` counted from 1: it holds the points
/// whose index (from 0) is `index - 1` modulo `count`, so that every slice gets points from all
/// over the grid (a grid's cost often grows along one axis).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which slice, 1 to `count`.
    pub index: usize,
    /// How many slices.
    pub count: usize,
}

impl Shard {
    /// Whether point `point` (counted from 0) is in this slice.
    #[must_use]
    pub fn holds(self, point: usize) -> bool {
        point % self.count == self.index - 1
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = SweepError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || SweepError::Shard { given: s.to_owned() };
        let (index, count) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (index.trim().parse::<usize>(), count.trim().parse::<usize>());
        match (index, count) {
            (Ok(index), Ok(count)) if (1..=MAX_SHARDS).contains(&count) && (1..=count).contains(&index) => {
                Ok(Self { index, count })
            }
            _ => Err(bad()),
        }
    }
}

/// One swept path and its values (RON text each): `PATH=v1,v2,...` or `PATH=lo:hi:step`.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepAxis {
    /// The path (`robots[fish].gait.frequency`).
    pub path: String,
    /// Its values, in order.
    pub values: Vec<String>,
}

/// Why a sweep cannot start.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SweepError {
    /// An axis that is not `PATH=VALUES`.
    #[error("--set {given}: {why}")]
    Axis {
        /// What was given.
        given: String,
        /// What is wrong.
        why: String,
    },
    /// A shard that is not `I/N`.
    #[error("--shard {given}: expected I/N, the I-th of N slices, with 1 <= I <= N <= {MAX_SHARDS}")]
    Shard {
        /// What was given.
        given: String,
    },
    /// Zipped axes of different lengths.
    #[error("--zip pairs the values of every --set, so each needs as many: they have {counts:?}")]
    ZipLengths {
        /// Each axis's count.
        counts: Vec<usize>,
    },
    /// Too many points.
    #[error("the sweep has {points} points, more than {max}: split it")]
    TooManyPoints {
        /// How many.
        points: usize,
        /// The limit.
        max: usize,
    },
    /// A point's scene does not read.
    #[error("point {index} ({values}): {error}")]
    Point {
        /// Its index.
        index: usize,
        /// Its values.
        values: String,
        /// The loader's error (boxed: a scene error is large, and a sweep's result is passed on).
        error: Box<SceneError>,
    },
}

/// Splits `text` at the commas outside brackets and strings.
fn split_values(text: &str) -> Vec<String> {
    let (mut out, mut depth, mut quoted, mut start) = (Vec::new(), 0i32, false, 0);
    for (i, c) in text.char_indices() {
        match c {
            '"' => quoted = !quoted,
            '(' | '[' | '{' if !quoted => depth += 1,
            ')' | ']' | '}' if !quoted => depth -= 1,
            ',' if !quoted && depth == 0 => {
                out.push(text[start..i].trim().to_owned());
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(text[start..].trim().to_owned());
    out
}

/// A number as the shortest of 12 significant digits (so that 0.1 + 2 x 0.1 reads 0.3).
fn decimal(value: f64) -> String {
    let text = format!("{value:.12e}");
    let Ok(rounded) = text.parse::<f64>() else { return text };
    let shown = format!("{rounded}");
    if shown.contains('.') || shown.contains('e') || shown.contains("inf") || shown.contains("NaN") {
        shown
    } else {
        format!("{shown}.0")
    }
}

impl FromStr for SweepAxis {
    type Err = SweepError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = |why: &str| SweepError::Axis { given: s.to_owned(), why: why.to_owned() };
        let (path, values) = s.split_once('=').ok_or_else(|| bad("expected PATH=VALUES"))?;
        let (path, values) = (path.trim(), values.trim());
        if path.is_empty() || values.is_empty() {
            return Err(bad("expected PATH=VALUES with both parts"));
        }
        let parts: Vec<&str> = values.split(':').collect();
        let is_range = parts.len() == 3 && parts.iter().all(|p| p.trim().parse::<f64>().is_ok());
        let values = if is_range {
            let [lo, hi, step] = [0, 1, 2].map(|i| parts[i].trim().parse::<f64>().unwrap_or(f64::NAN));
            if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0) {
                return Err(bad("expected a range lo:hi:step of finite numbers with a positive step"));
            }
            if hi < lo {
                return Err(bad("expected a range whose end is not below its start"));
            }
            let count = ((hi - lo) / step + 1e-9).floor() + 1.0;
            if count > MAX_SWEEP_POINTS as f64 {
                return Err(SweepError::TooManyPoints { points: count as usize, max: MAX_SWEEP_POINTS });
            }
            (0..count as usize).map(|k| decimal(lo + k as f64 * step)).collect()
        } else {
            let values = split_values(values);
            if values.iter().any(String::is_empty) {
                return Err(bad("expected values separated by commas, none empty"));
            }
            values
        };
        Ok(Self { path: path.to_owned(), values })
    }
}

/// Every point: the grid of all the axes' values (the last axis fastest), or with `zip` their
/// values side by side. Each point is its assignments, in the axes' order.
///
/// # Errors
/// Zipped axes of different lengths, or more than [`MAX_SWEEP_POINTS`] points (zipped or not: a
/// list of values, unlike a range, has no bound of its own).
pub fn points(axes: &[SweepAxis], zip: bool) -> Result<Vec<Vec<Assignment>>, SweepError> {
    let set = |axis: &SweepAxis, k: usize| Assignment { path: axis.path.clone(), value: axis.values[k].clone() };
    if zip {
        let counts: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        if counts.windows(2).any(|w| w[0] != w[1]) {
            return Err(SweepError::ZipLengths { counts });
        }
        let n = counts.first().copied().unwrap_or(0);
        if n > MAX_SWEEP_POINTS {
            return Err(SweepError::TooManyPoints { points: n, max: MAX_SWEEP_POINTS });
        }
        return Ok((0..n).map(|k| axes.iter().map(|a| set(a, k)).collect()).collect());
    }
    let total = axes.iter().try_fold(1usize, |n, a| n.checked_mul(a.values.len())).unwrap_or(usize::MAX);
    if total > MAX_SWEEP_POINTS {
        return Err(SweepError::TooManyPoints { points: total, max: MAX_SWEEP_POINTS });
    }
    Ok((0..total)
        .map(|mut k| {
            let mut point: Vec<Assignment> = Vec::with_capacity(axes.len());
            for axis in axes.iter().rev() {
                point.push(set(axis, k % axis.values.len()));
                k /= axis.values.len();
            }
            point.reverse();
            point
        })
        .collect())
}

/// A point's values, `path=value` joined by spaces.
#[must_use]
pub fn describe(point: &[Assignment]) -> String {
    point.iter().map(|a| format!("{}={}", a.path, a.value)).collect::<Vec<_>>().join(" ")
}

/// Every point's scene, read and checked before anything runs.
///
/// # Errors
/// The first point whose scene does not read, with its loader's error.
pub fn load_points(
    source: &SceneSource,
    registry: &Registry,
    points: &[Vec<Assignment>],
) -> Result<Vec<LoadedScene>, SweepError> {
    points
        .iter()
        .enumerate()
        .map(|(index, point)| {
            load_source_with(source, registry, point).map_err(|error| SweepError::Point {
                index,
                values: describe(point),
                error: Box::new(error),
            })
        })
        .collect()
}

/// How one point ended.
#[derive(Debug, Clone)]
pub struct PointResult {
    /// Its index among the points.
    pub index: usize,
    /// Its robots' summaries (of what ran, when it failed).
    pub summaries: Vec<RobotSummary>,
    /// Why it failed (it diverged, or its engine did not build), if it did.
    pub failure: Option<String>,
    /// Its wall time, s.
    pub wall_seconds: f64,
}

/// Each point's time series, when asked for: the CSV files of `nekton run --csv` in
/// `dir/<point>/`, sampled at `record_hz` (or the point's scene's rate, or every step).
#[derive(Clone, Debug)]
pub struct PointSeries {
    /// The folder of every point's folder.
    pub dir: PathBuf,
    /// The sampling rate, Hz, instead of the scene's.
    pub record_hz: Option<f64>,
    /// Also every force model's wrench on every link (`<robot>_forces.csv`) and on the whole robot
    /// (`<robot>_moments.csv`).
    pub forces: bool,
}

impl PointSeries {
    /// How often a point's scene is sampled.
    #[must_use]
    pub fn every(&self, scene: &LoadedScene) -> u64 {
        crate::record_every(self.record_hz.or(scene.record_hz), scene.settings.dt)
    }
}

/// Runs one point's scene, with its time series if asked for.
fn run_point(index: usize, sim: &mut Simulation, series: Option<&PointSeries>) -> Result<crate::RunOutcome, String> {
    let duration = sim.scene().duration;
    let Some(series) = series else {
        return sim.run(duration, 1, &mut [], Default::default()).map_err(|e| e.to_string());
    };
    let dir = series.dir.join(index.to_string());
    let mut csv = crate::CsvRecorder::create(&dir, sim, series.forces).map_err(|e| e.to_string())?;
    let every = series.every(sim.scene());
    sim.run(duration, every, &mut [&mut csv], Default::default()).map_err(|e| e.to_string())
}

/// Runs every point's scene (each with its index among the sweep's points) for its duration, in
/// parallel, with each point's time series if `series` asks for them, calling `done` as each
/// finishes (from the worker that ran it); returns the results in the order given.
pub fn run_points(
    scenes: &[(usize, LoadedScene)],
    series: Option<&PointSeries>,
    done: &(dyn Fn(&PointResult) + Sync),
) -> Vec<PointResult> {
    scenes
        .par_iter()
        .map(|&(index, ref scene)| {
            let started = Instant::now();
            let (summaries, failure) = match Simulation::new(scene.clone()) {
                Err(e) => (Vec::new(), Some(e.to_string())),
                Ok(mut sim) => match run_point(index, &mut sim, series) {
                    Ok(crate::RunOutcome::Done(s) | crate::RunOutcome::Interrupted(s)) => (s, None),
                    Ok(crate::RunOutcome::Diverged(s, divergence)) => (s, Some(divergence.to_string())),
                    Err(e) => (sim.summaries(), Some(e)),
                },
            };
            let result = PointResult { index, summaries, failure, wall_seconds: started.elapsed().as_secs_f64() };
            done(&result);
            result
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_read_lists_and_ranges() {
        let axis: SweepAxis = "robots[f].gait.frequency=0.5,1,1.5".parse().expect("a list");
        assert_eq!(axis.values, ["0.5", "1", "1.5"]);
        let axis: SweepAxis = "x=0.1:0.5:0.1".parse().expect("a range");
        assert_eq!(axis.values, ["0.1", "0.2", "0.3", "0.4", "0.5"]);
        let axis: SweepAxis = "p=(0.0, 1.0, 0.0),(1.0, 0.0, 0.0)".parse().expect("tuples");
        assert_eq!(axis.values, ["(0.0, 1.0, 0.0)", "(1.0, 0.0, 0.0)"]);
        for bad in ["x=1:2:0", "x=1:2:-1", "x=2:1:0.5", "x", "x=", "x=1,,2", "x=0:1e9:1e-3"] {
            assert!(bad.parse::<SweepAxis>().is_err(), "{bad}");
        }
    }

    #[test]
    fn a_grid_runs_the_last_axis_fastest_and_a_zip_pairs() {
        let a: SweepAxis = "a=1,2".parse().expect("axis");
        let b: SweepAxis = "b=x,y,z".parse().expect("axis");
        let grid = points(&[a.clone(), b.clone()], false).expect("grid");
        let shown: Vec<String> = grid.iter().map(|p| describe(p)).collect();
        assert_eq!(shown, ["a=1 b=x", "a=1 b=y", "a=1 b=z", "a=2 b=x", "a=2 b=y", "a=2 b=z"]);
        assert!(matches!(points(&[a.clone(), b], true), Err(SweepError::ZipLengths { .. })));
        let c: SweepAxis = "c=3,4".parse().expect("axis");
        let zipped: Vec<String> = points(&[a, c], true).expect("zip").iter().map(|p| describe(p)).collect();
        assert_eq!(zipped, ["a=1 c=3", "a=2 c=4"]);
    }

    #[test]
    fn a_zip_is_held_to_the_grids_bound() {
        // A list has no bound of its own: a zip of one list of 100 001 values is refused by
        // the count of its points, as a grid is.
        let values = std::iter::repeat_n("1", MAX_SWEEP_POINTS + 1).collect::<Vec<_>>().join(",");
        let axis: SweepAxis = format!("a={values}").parse().expect("a list");
        let refused = points(&[axis.clone(), axis.clone()], true).expect_err("too many points");
        assert_eq!(refused.to_string(), "the sweep has 100001 points, more than 100000: split it");
        let under = SweepAxis { values: axis.values[..MAX_SWEEP_POINTS].to_vec(), ..axis };
        assert_eq!(points(&[under], true).expect("at the bound").len(), MAX_SWEEP_POINTS);
    }

    #[test]
    fn shards_read_and_split_the_points_round_robin() {
        let shard: Shard = "2/3".parse().expect("a shard");
        let held: Vec<usize> = (0..8).filter(|&p| shard.holds(p)).collect();
        assert_eq!(held, [1, 4, 7]);
        assert_eq!(shard.to_string(), "2/3");
        for bad in ["0/3", "4/3", "1/0", "3", "a/b", "-1/2", "1/10001", "1/2/3"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }
}
