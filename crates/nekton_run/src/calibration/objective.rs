//! The error between a run's track and the target (`docs/calibration.md`, "Objectives"): a
//! weighted sum of terms, each the RMSE or the DTW distance of some of the target's columns,
//! after aligning the target in time (an unknown start offset) and in the horizontal frame (a
//! camera's axes: a turn about the vertical and a shift).

use super::target::{Column, Target};
use super::track::RunTrack;
use nekton_calibrate::{MAX_DTW_CELLS, dtw, dtw_cells, rmse};
use std::fmt;

/// How two series are compared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measure {
    /// Root-mean-square difference at the target's times.
    Rmse,
    /// Dynamic time warping, divided by the number of rows (a mean distance along the warp),
    /// within a Sakoe-Chiba band of `window` times the number of rows (at least one row). Only
    /// the band is computed, `rows x (2 band + 1)` cells at most, and [`Objective::check`]
    /// refuses more than [`MAX_DTW_CELLS`] of them: a band that is a fraction of the rows grows
    /// as the rows squared.
    Dtw {
        /// The band, a fraction of the rows, in (0, 1].
        window: f64,
    },
}

/// One term of the objective.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Term {
    /// The target's position columns together (the distance between positions, m).
    Position,
    /// One column.
    Column(Column),
}

impl Term {
    /// The term of a weight's name: `position` or a column's name.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        if name == "position" { Some(Term::Position) } else { Column::from_name(name).map(Term::Column) }
    }

    /// Its columns in `target`.
    fn columns(self, target: &Target) -> Vec<Column> {
        match self {
            Term::Position => target.columns.iter().map(|(c, _)| *c).filter(|c| c.is_position()).collect(),
            Term::Column(c) => target.column(c).map(|_| vec![c]).unwrap_or_default(),
        }
    }

    /// Its unit.
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            Term::Position => "m",
            Term::Column(c) => c.unit(),
        }
    }
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Term::Position => f.write_str("position"),
            Term::Column(c) => write!(f, "{c}"),
        }
    }
}

/// How the target is aligned with the run before the comparison.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Alignment {
    /// Fit a time offset (the run's time is the target's plus the offset) within this many
    /// seconds either way; `None`: the times as they are.
    pub time: Option<f64>,
    /// Fit a turn about the vertical and a shift of the target's positions (and the turn on its
    /// yaw).
    pub frame: bool,
}

/// The target's frame in the run's: `p_run = R_z(yaw) p_target + shift`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Frame {
    /// The turn about the vertical, deg.
    pub yaw_deg: f64,
    /// The shift, m.
    pub shift: [f64; 3],
}

/// The objective: a weighted sum of terms.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    /// How series are compared.
    pub measure: Measure,
    /// Each term with its weight (at least one, each weight finite and positive).
    pub terms: Vec<(Term, f64)>,
    /// The alignment.
    pub alignment: Alignment,
}

/// One evaluation of the objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The weighted sum.
    pub total: f64,
    /// Each term's error, in its unit.
    pub terms: Vec<f64>,
    /// The fitted time offset, s (0 without time alignment).
    pub offset: f64,
    /// The fitted frame (none without frame alignment).
    pub frame: Frame,
}

/// Why an objective cannot be built or evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ObjectiveError {
    /// A term whose columns the target does not have.
    #[error("the objective's term `{term}` needs a column the target {path} does not have (it has {has})")]
    MissingColumn {
        /// The term.
        term: String,
        /// The target.
        path: String,
        /// The columns it has.
        has: String,
    },
    /// A DTW whose band over the target's rows has more cells than one comparison may cost.
    #[error(
        "--objective dtw: the target's {rows} rows within a band of {band} rows fill {cells} cells a comparison, \
         more than {MAX_DTW_CELLS}: give a smaller --window or a coarser target (fewer rows)"
    )]
    DtwCost {
        /// The target's rows.
        rows: usize,
        /// The band's half width, rows.
        band: usize,
        /// The cells of one comparison.
        cells: u64,
    },
    /// Frame alignment without both horizontal positions.
    #[error("frame alignment turns the target's x and y, and the target {path} lacks one of them")]
    FrameNeedsXy {
        /// The target.
        path: String,
    },
    /// The target's times do not fall within the run.
    #[error(
        "the target's times {first} to {last} s (moved by up to {offset} s) do not fall within the run's {start} to {end} s"
    )]
    NoOverlap {
        /// The target's first time.
        first: f64,
        /// Its last time.
        last: f64,
        /// The largest offset tried.
        offset: f64,
        /// The run's first time.
        start: f64,
        /// Its last.
        end: f64,
    },
}

impl Objective {
    /// Checks the objective against the target.
    ///
    /// # Errors
    /// A term without its columns, frame alignment without x and y, or a DTW of more than
    /// [`MAX_DTW_CELLS`] cells a comparison.
    pub fn check(&self, target: &Target) -> Result<(), ObjectiveError> {
        for &(term, _) in &self.terms {
            if term.columns(target).is_empty() {
                let has = target.columns.iter().map(|(c, _)| c.name()).collect::<Vec<_>>().join(", ");
                return Err(ObjectiveError::MissingColumn { term: term.to_string(), path: target.path.clone(), has });
            }
        }
        if self.alignment.frame && (target.column(Column::X).is_none() || target.column(Column::Y).is_none()) {
            return Err(ObjectiveError::FrameNeedsXy { path: target.path.clone() });
        }
        if let Measure::Dtw { window } = self.measure {
            let rows = target.times.len();
            let band = band(window, rows);
            let cells = dtw_cells(rows, rows, Some(band));
            if cells > MAX_DTW_CELLS {
                return Err(ObjectiveError::DtwCost { rows, band, cells });
            }
        }
        Ok(())
    }

    /// The objective of `track` against `target` (checked with [`Self::check`]).
    ///
    /// # Errors
    /// [`ObjectiveError::NoOverlap`] when no allowed offset puts the target's times within the
    /// run.
    pub fn evaluate(&self, target: &Target, track: &RunTrack) -> Result<Evaluation, ObjectiveError> {
        let (first, last) = (target.times[0], target.times[target.times.len() - 1]);
        let (start, end) = track.span().unwrap_or((0.0, -1.0));
        let most = self.alignment.time.unwrap_or(0.0);
        let (lo, hi) = ((start - first).max(-most), (end - last).min(most));
        if lo > hi + 1e-12 {
            return Err(ObjectiveError::NoOverlap { first, last, offset: most, start, end });
        }
        let at = |offset: f64| self.at_offset(target, track, offset.clamp(lo, hi));
        if self.alignment.time.is_none() || hi - lo < 1e-12 {
            return Ok(at(lo.max(0.0).min(hi)));
        }
        // A grid over the allowed offsets at the target's mean spacing (at most 400 points), then a
        // golden-section search in the best cell's neighbourhood.
        let spacing = ((last - first) / (target.times.len() - 1) as f64).max((hi - lo) / 400.0);
        let steps = ((hi - lo) / spacing).ceil() as usize;
        let best = (0..=steps)
            .map(|k| lo + (k as f64 * spacing).min(hi - lo))
            .map(|o| (o, at(o).total))
            .fold((lo, f64::INFINITY), |best, (o, e)| if e < best.1 { (o, e) } else { best });
        let (mut a, mut b) = ((best.0 - spacing).max(lo), (best.0 + spacing).min(hi));
        let ratio = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..40 {
            let (c, d) = (b - ratio * (b - a), a + ratio * (b - a));
            if at(c).total < at(d).total { b = d } else { a = c }
        }
        let refined = at(0.5 * (a + b));
        Ok(if refined.total <= best.1 { refined } else { at(best.0) })
    }

    /// The target's columns moved into the run's frame by `frame` (positions turned and shifted,
    /// yaw turned).
    #[must_use]
    pub fn moved(target: &Target, frame: &Frame) -> Vec<(Column, Vec<f64>)> {
        let (s, c) = frame.yaw_deg.to_radians().sin_cos();
        let get = |col: Column| target.column(col);
        target
            .columns
            .iter()
            .map(|(column, values)| {
                let moved = match column {
                    Column::X => values
                        .iter()
                        .zip(get(Column::Y).unwrap_or(values))
                        .map(|(x, y)| c * x - s * y + frame.shift[0])
                        .collect(),
                    Column::Y => get(Column::X)
                        .unwrap_or(values)
                        .iter()
                        .zip(values)
                        .map(|(x, y)| s * x + c * y + frame.shift[1])
                        .collect(),
                    Column::Z => values.iter().map(|z| z + frame.shift[2]).collect(),
                    Column::Yaw => values.iter().map(|y| y + frame.yaw_deg).collect(),
                    Column::Roll | Column::Pitch => values.clone(),
                };
                (*column, moved)
            })
            .collect()
    }

    /// The evaluation with the run's times at the target's plus `offset`.
    fn at_offset(&self, target: &Target, track: &RunTrack, offset: f64) -> Evaluation {
        let run: Vec<(Column, Vec<f64>)> = target
            .columns
            .iter()
            .map(|(c, _)| (*c, target.times.iter().map(|t| track.at(*c, t + offset).unwrap_or(f64::NAN)).collect()))
            .collect();
        let frame = if self.alignment.frame { fit_frame(target, &run) } else { Frame::default() };
        let moved = Self::moved(target, &frame);
        let n = target.times.len();
        let terms: Vec<f64> = self
            .terms
            .iter()
            .map(|&(term, _)| {
                let columns = term.columns(target);
                let rows = |set: &[(Column, Vec<f64>)]| -> Vec<f64> {
                    let each: Vec<&[f64]> = columns.iter().filter_map(|&c| series(set, c)).collect();
                    (0..n).flat_map(|i| each.iter().map(move |s| s[i])).collect()
                };
                let (a, b) = (rows(&run), rows(&moved));
                let dims = columns.len();
                let error = match self.measure {
                    Measure::Rmse => rmse(&a, &b, dims),
                    Measure::Dtw { window } => dtw(&a, &b, dims, Some(band(window, n))).map(|d| d / n as f64),
                };
                error.unwrap_or(f64::INFINITY)
            })
            .collect();
        let total = self.terms.iter().zip(&terms).map(|((_, w), e)| w * e).sum();
        Evaluation { total, terms, offset, frame }
    }
}

/// The Sakoe-Chiba band of `window` (a fraction) over `rows` rows: at least one row.
fn band(window: f64, rows: usize) -> usize {
    ((window * rows as f64).round() as usize).max(1)
}

/// One column's values in a set of columns.
fn series(set: &[(Column, Vec<f64>)], column: Column) -> Option<&[f64]> {
    set.iter().find(|(k, _)| *k == column).map(|(_, v)| v.as_slice())
}

/// The turn about the vertical and the shift that bring the target's horizontal positions onto
/// the run's in the least-squares sense (two-dimensional Procrustes: with both sets centred, the
/// turn is `atan2(sum a x b, sum a . b)`; Kabsch 1976 in the plane), and the mean height gap.
fn fit_frame(target: &Target, run: &[(Column, Vec<f64>)]) -> Frame {
    let (Some(tx), Some(ty), Some(rx), Some(ry)) =
        (target.column(Column::X), target.column(Column::Y), series(run, Column::X), series(run, Column::Y))
    else {
        return Frame::default();
    };
    let n = tx.len() as f64;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / n;
    let (ctx, cty, crx, cry) = (mean(tx), mean(ty), mean(rx), mean(ry));
    let (mut cross, mut dot) = (0.0, 0.0);
    for i in 0..tx.len() {
        let (ax, ay, bx, by) = (tx[i] - ctx, ty[i] - cty, rx[i] - crx, ry[i] - cry);
        cross += ax * by - ay * bx;
        dot += ax * bx + ay * by;
    }
    let yaw = cross.atan2(dot);
    let (s, c) = yaw.sin_cos();
    let dz = match (target.column(Column::Z), series(run, Column::Z)) {
        (Some(tz), Some(rz)) => mean(rz) - mean(tz),
        _ => 0.0,
    };
    Frame { yaw_deg: yaw.to_degrees(), shift: [crx - (c * ctx - s * cty), cry - (s * ctx + c * cty), dz] }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A track and a target of the same circle-ish path, the target turned by 30 deg, shifted by
    /// (1, -2, 0.5) and started 0.3 s late.
    fn pair() -> (RunTrack, Target) {
        let path = |t: f64| [t.cos() + 0.2 * t, 0.5 * (2.0 * t).sin(), 0.1 * t, 0.0, 0.0, 20.0 * t];
        let mut track = RunTrack::new("r");
        for k in 0..=400 {
            let t = k as f64 * 0.01;
            track.times.push(t);
            for (v, p) in track.values.iter_mut().zip(path(t)) {
                v.push(p);
            }
        }
        let (s, c) = (-30f64).to_radians().sin_cos();
        let times: Vec<f64> = (0..=200).map(|k| k as f64 * 0.01).collect();
        let point = |t: f64| path(t + 0.3);
        let columns = vec![
            (Column::X, times.iter().map(|&t| c * (point(t)[0] - 1.0) - s * (point(t)[1] + 2.0)).collect()),
            (Column::Y, times.iter().map(|&t| s * (point(t)[0] - 1.0) + c * (point(t)[1] + 2.0)).collect()),
            (Column::Z, times.iter().map(|&t| point(t)[2] - 0.5).collect()),
            (Column::Yaw, times.iter().map(|&t| point(t)[5] - 30.0).collect()),
        ];
        (track, Target { path: "t.csv".into(), times, columns })
    }

    #[test]
    fn time_and_frame_alignment_recover_the_offset_the_turn_and_the_shift() {
        let (track, target) = pair();
        let objective = Objective {
            measure: Measure::Rmse,
            terms: vec![(Term::Position, 1.0), (Term::Column(Column::Yaw), 0.01)],
            alignment: Alignment { time: Some(1.0), frame: true },
        };
        objective.check(&target).expect("the columns are there");
        let e = objective.evaluate(&target, &track).expect("overlaps");
        assert!((e.offset - 0.3).abs() < 1e-4, "{e:?}");
        assert!((e.frame.yaw_deg - 30.0).abs() < 1e-3, "{e:?}");
        // The target is R(-30 deg) (p - (1, -2)) and z - 0.5, so p = R(30 deg) p_target + (1, -2, 0.5).
        for (got, want) in e.frame.shift.iter().zip([1.0, -2.0, 0.5]) {
            assert!((got - want).abs() < 1e-3, "{e:?}");
        }
        assert!(e.terms[0] < 1e-3 && e.terms[1] < 1e-2, "{e:?}");
        // Without alignment the same pair is far apart.
        let plain = Objective { alignment: Alignment::default(), ..objective.clone() };
        assert!(plain.evaluate(&target, &track).expect("overlaps").terms[0] > 0.5);
    }

    #[test]
    fn a_target_beyond_the_run_or_without_a_terms_column_is_refused() {
        let (mut track, target) = pair();
        let objective = Objective {
            measure: Measure::Rmse,
            terms: vec![(Term::Column(Column::Pitch), 1.0)],
            alignment: Alignment::default(),
        };
        assert!(matches!(objective.check(&target), Err(ObjectiveError::MissingColumn { .. })));
        track.times.truncate(100);
        for v in &mut track.values {
            v.truncate(100);
        }
        let objective = Objective { terms: vec![(Term::Position, 1.0)], ..objective };
        assert!(matches!(objective.evaluate(&target, &track), Err(ObjectiveError::NoOverlap { .. })));
    }

    #[test]
    fn a_dtw_of_more_cells_than_its_bound_is_refused() {
        // 10 001 rows: a band of all of them is 100 020 001 cells, over the bound; a tenth of
        // them, 1000, is 10 001 x 2001 less the corners' 1000 x 1001.
        let times: Vec<f64> = (0..=10_000).map(|k| k as f64 * 1e-4).collect();
        let target = Target { path: "t.csv".into(), columns: vec![(Column::Z, times.clone())], times };
        let banded = |window: f64| Objective {
            measure: Measure::Dtw { window },
            terms: vec![(Term::Position, 1.0)],
            alignment: Alignment::default(),
        };
        let refused = banded(1.0).check(&target).expect_err("over the bound");
        assert_eq!(refused, ObjectiveError::DtwCost { rows: 10_001, band: 10_001, cells: 100_020_001 });
        assert!(refused.to_string().contains("give a smaller --window or a coarser target"), "{refused}");
        banded(0.1).check(&target).expect("19 011 001 cells");
    }
}
