//! A measured trajectory to fit: a CSV file of time and any of the robot root's position and
//! orientation (`docs/calibration.md`, "The target").
//!
//! Columns, by header name (any order, others ignored):
//! - `time`, s: strictly increasing;
//! - `x`, `y`, `z`, m: the root's centre in the world frame (x forward at the robot's initial
//!   heading in a shipped scene, y left, z up);
//! - `roll`, `pitch`, `yaw`, degrees: the root's orientation as [`angles`] defines them, the
//!   angles a scene's `pose` takes (so pitch is positive nose down: the cycle metrics'
//!   `final_pitch_deg`, nose up, is its negative);
//! - or `qw`, `qx`, `qy`, `qz`: the root's orientation as a quaternion (what `nekton run --csv`
//!   writes, so that a run is a target), turned into roll, pitch and yaw.

use glam::{DQuat, DVec3};
use nekton_core::attitude::ContinuousAngles;
use std::fmt;

/// One fitted column of a trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Column {
    /// World x, m.
    X,
    /// World y, m.
    Y,
    /// World z, m.
    Z,
    /// Roll, deg.
    Roll,
    /// Pitch, deg.
    Pitch,
    /// Yaw, deg.
    Yaw,
}

impl Column {
    /// Every column, in order.
    pub const ALL: [Column; 6] = [Column::X, Column::Y, Column::Z, Column::Roll, Column::Pitch, Column::Yaw];

    /// Its header name.
    #[must_use]
    pub fn name(self) -> &'static str {
        ["x", "y", "z", "roll", "pitch", "yaw"][self as usize]
    }

    /// Its unit.
    #[must_use]
    pub fn unit(self) -> &'static str {
        if self.is_position() { "m" } else { "deg" }
    }

    /// A position column (x, y or z).
    #[must_use]
    pub fn is_position(self) -> bool {
        matches!(self, Column::X | Column::Y | Column::Z)
    }

    /// The column of a header name.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

impl fmt::Display for Column {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A root's orientation as `(roll, pitch, yaw)`, degrees: the Z-Y-X angles of
/// `R = R_z(yaw) R_y(pitch) R_x(roll)`, as a scene's `pose` composes them. With the root's axes
/// `x`, `y`, `z` in the world: yaw `atan2(x_y, x_x)` (the heading), pitch `asin(-x_z)` (positive
/// nose down, the turn about +y), roll `atan2(y_z, z_z)` (positive left side up).
#[must_use]
pub fn angles(rotation: DQuat) -> [f64; 3] {
    let (x, y, z) = (rotation * DVec3::X, rotation * DVec3::Y, rotation * DVec3::Z);
    [y.z.atan2(z.z).to_degrees(), (-x.z).clamp(-1.0, 1.0).asin().to_degrees(), x.y.atan2(x.x).to_degrees()]
}

/// Removes the jumps of 360 deg from an angle's series (each value within 180 deg of the one
/// before), so that errors compare turns, not their wrapping.
pub fn unwrap_degrees(series: &mut [f64]) {
    for i in 1..series.len() {
        let turns = ((series[i] - series[i - 1]) / 360.0).round();
        series[i] -= 360.0 * turns;
    }
}

/// A target that cannot be read, located in its file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{path}:{line}:{column}: {message}")]
pub struct TargetError {
    /// The file.
    pub path: String,
    /// Its line, from 1.
    pub line: usize,
    /// Its column (character), from 1.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// Most rows of a target.
pub const MAX_TARGET_ROWS: usize = 1_000_000;

/// A measured trajectory: its times and its columns' values.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// Where it was read from.
    pub path: String,
    /// Times, s, strictly increasing.
    pub times: Vec<f64>,
    /// Its columns and their values at the times, in [`Column::ALL`]'s order.
    pub columns: Vec<(Column, Vec<f64>)>,
}

impl Target {
    /// The values of `column`, if the target has it.
    #[must_use]
    pub fn column(&self, column: Column) -> Option<&[f64]> {
        self.columns.iter().find(|(c, _)| *c == column).map(|(_, v)| v.as_slice())
    }

    /// The length of the path its positions trace (the sum of the steps between rows over the
    /// position columns it has), m.
    #[must_use]
    pub fn path_length(&self) -> f64 {
        let positions: Vec<&[f64]> =
            self.columns.iter().filter(|(c, _)| c.is_position()).map(|(_, v)| v.as_slice()).collect();
        (1..self.times.len()).map(|i| positions.iter().map(|v| (v[i] - v[i - 1]).powi(2)).sum::<f64>().sqrt()).sum()
    }

    /// Reads a target's text.
    ///
    /// # Errors
    /// No `time` column, no column to fit, a cell that is not a finite number, times that do not
    /// increase, fewer than two rows or more than [`MAX_TARGET_ROWS`]: located at the line and the
    /// cell.
    pub fn parse(path: &str, text: &str) -> Result<Self, TargetError> {
        let fail = |line, column, message| TargetError { path: path.to_owned(), line, column, message };
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let header = Header::read(lines.next(), fail)?;
        let mut target = Target {
            path: path.to_owned(),
            times: Vec::new(),
            columns: header.columns.iter().map(|&c| (c, Vec::new())).collect(),
        };
        let mut attitude = ContinuousAngles::new();
        for (index, line) in lines {
            if target.times.len() == MAX_TARGET_ROWS {
                return Err(fail(index + 1, 1, format!("more than {MAX_TARGET_ROWS} rows")));
            }
            target.read_row(&header, (index, line), &mut attitude, fail)?;
        }
        if target.times.len() < 2 {
            return Err(fail(
                header.line + 1,
                1,
                format!("expected at least two rows of values, found {}", target.times.len()),
            ));
        }
        // Angles given as columns are unwrapped (a tracker's series may wrap at +-180 deg); those
        // from quaternions are continuous already, solution by solution.
        for (column, values) in &mut target.columns {
            let given = header.wanted.iter().any(|(c, i)| c == column && i.is_some());
            if !column.is_position() && given {
                unwrap_degrees(values);
            }
        }
        Ok(target)
    }

    /// Reads one row (`index` its line, from 0) into the times and the columns.
    fn read_row(
        &mut self,
        header: &Header<'_>,
        (index, line): (usize, &str),
        attitude: &mut ContinuousAngles,
        fail: impl Fn(usize, usize, String) -> TargetError,
    ) -> Result<(), TargetError> {
        let cells: Vec<(usize, &str)> = cell_positions(line);
        let number = |at: usize, name: &str| -> Result<f64, TargetError> {
            let Some(&(col, cell)) = cells.get(at) else {
                return Err(fail(
                    index + 1,
                    line.len() + 1,
                    format!("expected {} cells (as the header), found {}", header.names.len(), cells.len()),
                ));
            };
            match cell.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(fail(index + 1, col, format!("{name}: expected a finite number, got `{}`", cell.trim()))),
            }
        };
        let t = number(header.time, "time")?;
        if let Some(&last) = self.times.last()
            && t <= last
        {
            return Err(fail(
                index + 1,
                cells[header.time].0,
                format!("time {t} s does not come after the row before's {last} s"),
            ));
        }
        self.times.push(t);
        let from_quaternion = match header.quaternion {
            Some(q) => {
                let [w, x, y, z] = [number(q[0], "qw")?, number(q[1], "qx")?, number(q[2], "qy")?, number(q[3], "qz")?];
                let rotation = DQuat::from_xyzw(x, y, z, w);
                if rotation.length() <= 0.5 {
                    return Err(fail(index + 1, cells[q[0]].0, "qw, qx, qy, qz: expected a unit quaternion".into()));
                }
                Some(attitude.next(angles(rotation.normalize())))
            }
            None => None,
        };
        for (column, values) in &mut self.columns {
            let given = header.wanted.iter().find(|(c, _)| c == column).and_then(|(_, i)| *i);
            let value = match (given, from_quaternion) {
                (Some(i), _) => number(i, column.name())?,
                (None, Some(a)) => a[*column as usize - 3],
                (None, None) => unreachable!("a column is kept only if it is given or has a quaternion"),
            };
            values.push(value);
        }
        Ok(())
    }
}

/// What a target's header says: where its time, its columns and its quaternion are.
struct Header<'a> {
    /// Its line, from 0.
    line: usize,
    /// Every column's name, in order.
    names: Vec<&'a str>,
    /// The `time` column.
    time: usize,
    /// The `qw, qx, qy, qz` columns, when all four are there.
    quaternion: Option<[usize; 4]>,
    /// Each fittable column with the column it is given in, if it is.
    wanted: Vec<(Column, Option<usize>)>,
    /// The columns the target has: positions given, angles given or from the quaternion.
    columns: Vec<Column>,
}

impl<'a> Header<'a> {
    /// The header from the first line that is not blank or a comment (`index` from 0).
    fn read(
        first: Option<(usize, &'a str)>,
        fail: impl Fn(usize, usize, String) -> TargetError,
    ) -> Result<Self, TargetError> {
        let Some((line, header)) = first else {
            return Err(fail(
                1,
                1,
                "expected a header line naming the columns (time, x, y, z, roll, pitch, yaw)".into(),
            ));
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let find = |name: &str| names.iter().position(|n| *n == name);
        let Some(time) = find("time") else {
            return Err(fail(line + 1, 1, format!("expected a `time` column; the header has {}", names.join(", "))));
        };
        let quaternion = ["qw", "qx", "qy", "qz"].map(find);
        let quaternion = quaternion.iter().all(Option::is_some).then(|| quaternion.map(|i| i.unwrap_or(0)));
        let wanted: Vec<(Column, Option<usize>)> = Column::ALL.iter().map(|&c| (c, find(c.name()))).collect();
        let has_angle = |c: Column| wanted.iter().any(|(w, i)| *w == c && i.is_some()) || quaternion.is_some();
        let columns: Vec<Column> = Column::ALL
            .into_iter()
            .filter(|&c| if c.is_position() { find(c.name()).is_some() } else { has_angle(c) })
            .collect();
        if columns.is_empty() {
            return Err(fail(
                line + 1,
                1,
                format!(
                    "expected at least one of x, y, z, roll, pitch, yaw (or qw, qx, qy, qz); the header has {}",
                    names.join(", ")
                ),
            ));
        }
        Ok(Self { line, names, time, quaternion, wanted, columns })
    }
}

/// The cells of a CSV line with the character column (from 1) each starts at.
pub(super) fn cell_positions(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, c) in line.char_indices() {
        if c == ',' {
            out.push((line[..start].chars().count() + 1, &line[start..i]));
            start = i + 1;
        }
    }
    out.push((line[..start].chars().count() + 1, &line[start..]));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_target_reads_named_columns_or_a_runs_quaternion() {
        let text = "time,z,x,pitch\n0.0,1.0,0.0,0.0\n0.5,0.9,0.1,10.0\n";
        let target = Target::parse("t.csv", text).expect("reads");
        assert_eq!(target.times, [0.0, 0.5]);
        let names: Vec<&str> = target.columns.iter().map(|(c, _)| c.name()).collect();
        assert_eq!(names, ["x", "z", "pitch"]);
        assert_eq!(target.column(Column::Z), Some(&[1.0, 0.9][..]));
        assert!((target.path_length() - 0.02f64.sqrt()).abs() < 1e-12);
        // 30 deg about +y (a pose's pitch_deg: 30, nose down): the quaternion (w, x, y, z) =
        // (cos 15 deg, 0, sin 15 deg, 0).
        let (s, c) = (15f64.to_radians().sin(), 15f64.to_radians().cos());
        let text = format!("step,time,x,y,z,qw,qx,qy,qz\n0,0.0,0,0,0,1,0,0,0\n1,0.1,0,0,0,{c},0,{s},0\n");
        let target = Target::parse("run.csv", &text).expect("reads a run's CSV");
        let pitch = target.column(Column::Pitch).expect("pitch from the quaternion");
        assert!((pitch[1] - 30.0).abs() < 1e-9, "{pitch:?}");
        assert_eq!(target.column(Column::Roll).map(|r| r[1].abs() < 1e-9), Some(true));
    }

    #[test]
    fn a_bad_target_is_located_at_its_line_and_cell() {
        for (text, expected) in [
            ("x,y\n0,1\n", "t.csv:1:1: expected a `time` column"),
            ("time,vx\n0,1\n1,2\n", "t.csv:1:1: expected at least one of x"),
            ("time,x\n0,1\n0.5,abc\n", "t.csv:3:5: x: expected a finite number, got `abc`"),
            ("time,x\n0,1\n0,2\n", "t.csv:3:1: time 0 s does not come after"),
            ("time,x\n0,1\n", "t.csv:1:1: expected at least two rows"),
            ("time,x\n0,1\n1\n", "t.csv:3:2: expected 2 cells"),
        ] {
            let error = Target::parse("t.csv", text).expect_err(text).to_string();
            assert!(error.starts_with(expected), "{text:?}: {error}");
        }
    }

    #[test]
    fn angles_are_the_poses_own() {
        // A pose of yaw 10, pitch 20, roll 30 deg is R_z(10) R_y(20) R_x(30).
        let r = |deg: f64| deg.to_radians();
        let rotation =
            DQuat::from_rotation_z(r(10.0)) * DQuat::from_rotation_y(r(20.0)) * DQuat::from_rotation_x(r(30.0));
        for (got, want) in angles(rotation).iter().zip([30.0, 20.0, 10.0]) {
            assert!((got - want).abs() < 1e-9, "{:?}", angles(rotation));
        }
    }

    #[test]
    fn angles_unwrap_across_half_a_turn() {
        let mut yaw = vec![170.0, 179.0, -179.0, -170.0];
        unwrap_degrees(&mut yaw);
        assert_eq!(yaw, [170.0, 179.0, 181.0, 190.0]);
    }
}
