//! Per-cycle metrics as a target: a table of a robot's gait cycles (the `<robot>_cycles.csv` a run
//! writes, or a paper's per-cycle table) against the run's own cycles (`docs/calibration.md`,
//! "Per-cycle metrics").
//!
//! The table has a `cycle` column (numbered as the run numbers them: 0 is the first whole cycle
//! after settling) and any of the run's cycle metrics by their CSV names (`surge`, `heave`,
//! `max_speed`, `mean_speed`, `final_pitch_deg`, `final_yaw_deg`, `tail_excursion`,
//! `positive_work`, `net_work`, `max_pitch_rate_deg_s`, `mean_pitch_rate_deg_s`, `peak_yaw_rate_deg_s`,
//! `mean_yaw_rate_deg_s`); other columns are
//! ignored, an empty cell is a value the table does not give. Each metric is a term: the RMS over
//! the table's cycles of `(run - table) / s`, with `s` the RMS of the table's own values of that
//! metric, so that metrics of different units weigh alike.

use super::target::{MAX_TARGET_ROWS, TargetError, cell_positions};
use nekton_core::CycleRecord;
use std::collections::{BTreeMap, BTreeSet};

/// The cycle metrics a table may give, by their CSV names.
pub const CYCLE_METRICS: [&str; 13] = [
    "surge",
    "heave",
    "max_speed",
    "mean_speed",
    "final_pitch_deg",
    "final_yaw_deg",
    "tail_excursion",
    "positive_work",
    "net_work",
    "max_pitch_rate_deg_s",
    "mean_pitch_rate_deg_s",
    "peak_yaw_rate_deg_s",
    "mean_yaw_rate_deg_s",
];

/// A metric of a cycle by its CSV name.
#[must_use]
pub fn metric(record: &CycleRecord, name: &str) -> Option<f64> {
    Some(match name {
        "surge" => record.surge,
        "heave" => record.heave,
        "max_speed" => record.max_speed,
        "mean_speed" => record.mean_speed,
        "final_pitch_deg" => record.final_pitch_deg,
        "final_yaw_deg" => record.final_yaw_deg,
        "tail_excursion" => record.tail_excursion,
        "positive_work" => record.positive_work,
        "net_work" => record.net_work,
        "max_pitch_rate_deg_s" => record.max_pitch_rate_deg_s,
        "peak_yaw_rate_deg_s" => record.peak_yaw_rate_deg_s,
        "mean_yaw_rate_deg_s" => record.mean_yaw_rate_deg_s,
        "mean_pitch_rate_deg_s" => record.mean_pitch_rate_deg_s,
        _ => return None,
    })
}

/// A per-cycle table: for each metric, its value in each cycle that gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct CycleTarget {
    /// Where it was read from.
    pub path: String,
    /// Each metric and its `(cycle, value)` pairs, in [`CYCLE_METRICS`]' order.
    pub metrics: Vec<(&'static str, Vec<(usize, f64)>)>,
}

impl CycleTarget {
    /// The values of `metric`, if the table gives it.
    #[must_use]
    pub fn metric(&self, name: &str) -> Option<&[(usize, f64)]> {
        self.metrics.iter().find(|(m, _)| *m == name).map(|(_, v)| v.as_slice())
    }

    /// The highest cycle the table names.
    #[must_use]
    pub fn last_cycle(&self) -> usize {
        self.metrics.iter().flat_map(|(_, v)| v.iter().map(|(c, _)| *c)).max().unwrap_or(0)
    }

    /// Reads a table's text.
    ///
    /// # Errors
    /// No `cycle` column or no metric, a cycle that is not a whole number or comes twice, a value
    /// that is not a finite number, more than [`MAX_TARGET_ROWS`] rows (a trajectory's bound):
    /// located at its line and cell.
    pub fn parse(path: &str, text: &str) -> Result<Self, TargetError> {
        let fail =
            |line: usize, column: usize, message: String| TargetError { path: path.to_owned(), line, column, message };
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let Some((header_line, header)) = lines.next() else {
            return Err(fail(1, 1, "expected a header line naming the columns (cycle and the metrics)".into()));
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let Some(cycle) = names.iter().position(|n| *n == "cycle") else {
            return Err(fail(
                header_line + 1,
                1,
                format!("expected a `cycle` column; the header has {}", names.join(", ")),
            ));
        };
        let given: Vec<(&'static str, usize)> =
            CYCLE_METRICS.iter().filter_map(|&m| names.iter().position(|n| *n == m).map(|i| (m, i))).collect();
        if given.is_empty() {
            return Err(fail(
                header_line + 1,
                1,
                format!(
                    "expected at least one cycle metric ({}); the header has {}",
                    CYCLE_METRICS.join(", "),
                    names.join(", ")
                ),
            ));
        }
        let mut metrics: Vec<(&'static str, Vec<(usize, f64)>)> = given.iter().map(|&(m, _)| (m, Vec::new())).collect();
        let mut seen = BTreeSet::new();
        for (index, line) in lines {
            if seen.len() == MAX_TARGET_ROWS {
                return Err(fail(index + 1, 1, format!("more than {MAX_TARGET_ROWS} rows")));
            }
            let cells = cell_positions(line);
            let column_of = |i: usize| cells.get(i).map_or(line.chars().count() + 1, |c| c.0);
            let text_of = |i: usize| cells.get(i).map_or("", |c| c.1.trim());
            let k = text_of(cycle).parse::<usize>().map_err(|_| {
                fail(index + 1, column_of(cycle), format!("cycle: expected a whole number, got `{}`", text_of(cycle)))
            })?;
            if !seen.insert(k) {
                return Err(fail(index + 1, column_of(cycle), format!("cycle {k} comes twice")));
            }
            for ((name, i), (_, values)) in given.iter().zip(&mut metrics) {
                let cell = text_of(*i);
                if cell.is_empty() {
                    continue;
                }
                match cell.parse::<f64>() {
                    Ok(v) if v.is_finite() => values.push((k, v)),
                    _ => {
                        return Err(fail(
                            index + 1,
                            column_of(*i),
                            format!("{name}: expected a finite number, got `{cell}`"),
                        ));
                    }
                }
            }
        }
        metrics.retain(|(_, v)| !v.is_empty());
        if metrics.is_empty() {
            return Err(fail(header_line + 1, 1, "expected at least one row with a metric's value".into()));
        }
        Ok(Self { path: path.to_owned(), metrics })
    }

    /// The error of each of `terms` (metric names the table gives) for the run's `cycles`.
    ///
    /// # Errors
    /// The run lacks a cycle the table names.
    pub fn errors(&self, terms: &[String], cycles: &[CycleRecord]) -> Result<Vec<f64>, String> {
        // By number, so that a table of many cycles against a run of many costs no more than
        // their sorting (the first of a number the run gives twice, as a search in order finds).
        let mut by_number: BTreeMap<usize, &CycleRecord> = BTreeMap::new();
        for record in cycles {
            by_number.entry(record.index).or_insert(record);
        }
        terms
            .iter()
            .map(|name| {
                let values = self.metric(name).unwrap_or_default();
                let scale = (values.iter().map(|(_, v)| v * v).sum::<f64>() / values.len().max(1) as f64).sqrt();
                let scale = if scale > 0.0 { scale } else { 1.0 };
                let mut sum = 0.0;
                for &(k, want) in values {
                    let record = by_number.get(&k).ok_or_else(|| {
                        format!(
                            "the run has {} whole cycles (0 to {}); the table names cycle {k}",
                            cycles.len(),
                            cycles.len().saturating_sub(1)
                        )
                    })?;
                    let got = metric(record, name).unwrap_or(f64::NAN);
                    sum += ((got - want) / scale).powi(2);
                }
                Ok((sum / values.len().max(1) as f64).sqrt())
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cycle(index: usize, mean_speed: f64, final_pitch_deg: f64) -> CycleRecord {
        CycleRecord {
            index,
            start: 0.0,
            end: 0.0,
            surge: 0.0,
            heave: 0.0,
            max_speed: 0.0,
            mean_speed,
            final_pitch_deg,
            final_yaw_deg: 0.0,
            tail_excursion: 0.0,
            positive_work: 0.0,
            net_work: 0.0,
            tow_impulse: 0.0,
            max_pitch_rate_deg_s: 0.0,
            mean_pitch_rate_deg_s: 0.0,
            peak_yaw_rate_deg_s: 0.0,
            mean_yaw_rate_deg_s: 0.0,
        }
    }

    #[test]
    fn a_cycle_table_reads_and_scores_each_metric_by_its_own_scale() {
        let text = "# a paper's table\ncycle,mean_speed,final_pitch_deg,note\n0,0.3,3.0,x\n1,0.4,,y\n";
        let table = CycleTarget::parse("t.csv", text).expect("reads");
        assert_eq!(table.metric("mean_speed"), Some(&[(0, 0.3), (1, 0.4)][..]));
        assert_eq!(table.metric("final_pitch_deg"), Some(&[(0, 3.0)][..]));
        assert_eq!(table.last_cycle(), 1);
        // Run: mean speed 0.33 and 0.4 (scale sqrt((0.09 + 0.16) / 2) = 0.353553): errors 0.03 and
        // 0, so sqrt((0.03 / 0.353553)^2 / 2) = 0.06; pitch 4 against 3 on a scale of 3: 1/3.
        let run = [cycle(0, 0.33, 4.0), cycle(1, 0.4, 0.0)];
        let errors = table.errors(&["mean_speed".into(), "final_pitch_deg".into()], &run).expect("both cycles");
        assert!((errors[0] - 0.06).abs() < 1e-12 && (errors[1] - 1.0 / 3.0).abs() < 1e-12, "{errors:?}");
        assert!(table.errors(&["mean_speed".into()], &run[..1]).is_err(), "cycle 1 is missing");
    }

    #[test]
    fn a_bad_cycle_table_is_located() {
        for (text, expected) in [
            ("mean_speed\n0.1\n", "t.csv:1:1: expected a `cycle` column"),
            ("cycle,speed\n0,1\n", "t.csv:1:1: expected at least one cycle metric"),
            ("cycle,mean_speed\n0,abc\n", "t.csv:2:3: mean_speed: expected a finite number"),
            ("cycle,mean_speed\n1.5,0.1\n", "t.csv:2:1: cycle: expected a whole number"),
            ("cycle,mean_speed\n0,0.1\n0,0.2\n", "t.csv:3:1: cycle 0 comes twice"),
        ] {
            let error = CycleTarget::parse("t.csv", text).expect_err(text).to_string();
            assert!(error.starts_with(expected), "{text:?}: {error}");
        }
    }

    #[test]
    fn a_cycle_table_has_a_trajectorys_bound_on_its_rows() {
        let rows = |count: usize| -> String {
            let mut text = String::from("# cycles\ncycle,mean_speed\n");
            for k in 0..count {
                text.push_str(&format!("{k},0.1\n"));
            }
            text
        };
        let table = CycleTarget::parse("t.csv", &rows(MAX_TARGET_ROWS)).expect("at the bound");
        assert_eq!(table.last_cycle(), MAX_TARGET_ROWS - 1);
        // The row after the millionth, on line 2 + 1 000 000 + 1 (the comment and the header first).
        let error = CycleTarget::parse("t.csv", &rows(MAX_TARGET_ROWS + 1)).expect_err("over it").to_string();
        assert_eq!(error, "t.csv:1000003:1: more than 1000000 rows");
    }
}
