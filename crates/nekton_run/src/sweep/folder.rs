//! A sweep's folder: its record (`sweep.ron`: what was swept, from which scene, by which command)
//! and its results (`results.csv`, `results.jsonl`), one row per point and robot, appended as
//! each point finishes, so that a rerun resumes where it stopped.

use super::{PointResult, Shard};
use crate::file_error::{FileError, file};
use crate::{OutputError, Outputs};
use nekton_scene::Assignment;
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a sweep's folder cannot be read, opened or written. The messages name the command line's
/// `--out`, the flag that gives the folder.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum FolderError {
    /// A file that cannot be read, made, opened or written.
    #[error(transparent)]
    File(#[from] FileError),
    /// A record that does not parse.
    #[error("{}:{message}", path.display())]
    Record {
        /// The record's file.
        path: PathBuf,
        /// ron's message.
        message: String,
    },
    /// A record that cannot be written out.
    #[error("cannot write the sweep's record")]
    RecordText(#[source] ron::Error),
    /// The folder holds something else.
    #[error("{0}: give another --out")]
    Taken(String),
    /// A folder or file of the outputs cannot be made.
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// The columns after the swept paths.
const COLUMNS: &str =
    "robot,status,U,BL_per_s,St,A_over_L,Re,stride_length,P_plus,E_plus_per_m,COT,tow_force,wall_s,message";

/// The record's file name.
pub const RECORD: &str = "sweep.ron";
/// The CSV results' file name.
pub const CSV: &str = "results.csv";
/// The JSON-lines results' file name.
pub const JSONL: &str = "results.jsonl";

/// A CSV field: quoted when it holds a comma or a quote; a line break becomes a space, so that
/// every row is one line.
fn field(text: &str) -> String {
    let text = text.replace(['\r', '\n'], " ");
    if text.contains([',', '"']) { format!("\"{}\"", text.replace('"', "\"\"")) } else { text }
}

fn number(value: Option<f64>) -> String {
    value.map_or_else(String::new, |v| format!("{v}"))
}

/// FNV-1a, 64 bits: a hash that stays the same across Rust versions and machines.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// What makes two sweeps the same one: the scene's text, the swept values and how they combine.
fn sweep_key(scene_text: &str, set: &[String], zip: bool) -> String {
    let mut what = scene_text.to_owned();
    for set in set {
        what.push('\n');
        what.push_str(set);
    }
    what.push_str(if zip { "\nzip" } else { "\ngrid" });
    format!("{:016x}", fnv1a(what.as_bytes()))
}

/// The folder's record of its sweep, `sweep.ron`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct Record {
    /// The sweep's identity: FNV-1a of the scene's text, the `--set` values and `zip`.
    pub key: String,
    /// The scene file as given.
    pub scene: String,
    /// FNV-1a of the scene's text.
    pub scene_fnv1a64: String,
    /// The engine that ran it.
    pub engine: String,
    /// The command line that made the folder.
    pub command: String,
    /// The swept values, as given.
    pub set: Vec<String>,
    /// Whether the values were paired.
    pub zip: bool,
    /// How many points the whole sweep has (absent in folders of older versions).
    #[serde(default)]
    pub points: Option<usize>,
    /// The slice of the points this folder holds, `(I, N)`, if it is a shard.
    #[serde(default)]
    pub shard: Option<(usize, usize)>,
    /// The shard folders it was joined from, if it was merged.
    #[serde(default)]
    pub merged_from: Vec<String>,
}

impl Record {
    /// The record of a sweep of `points` points of the scene at `scene` (its text `scene_text`),
    /// its values `set` (each `PATH=VALUES` as given), paired (`zip`) or on a grid, the slice
    /// `shard` of them, made by `command`.
    #[must_use]
    pub fn new(
        (scene, scene_text): (&Path, &str),
        (set, zip): (&[String], bool),
        points: usize,
        shard: Option<Shard>,
        command: String,
    ) -> Self {
        Self {
            key: sweep_key(scene_text, set, zip),
            scene: scene.to_string_lossy().into_owned(),
            scene_fnv1a64: format!("{:016x}", fnv1a(scene_text.as_bytes())),
            engine: format!("nekton {}", env!("CARGO_PKG_VERSION")),
            command,
            set: set.to_vec(),
            zip,
            points: Some(points),
            shard: shard.map(|s| (s.index, s.count)),
            merged_from: Vec::new(),
        }
    }

    /// The shard, if it is one.
    #[must_use]
    pub fn shard(&self) -> Option<Shard> {
        self.shard.map(|(index, count)| Shard { index, count })
    }

    /// Reads a folder's record.
    ///
    /// # Errors
    /// A record that cannot be read or does not parse.
    pub fn read(dir: &Path) -> Result<Self, FolderError> {
        let path = dir.join(RECORD);
        let text = std::fs::read_to_string(&path).map_err(file("read", &path))?;
        ron::from_str(&text).map_err(|e| FolderError::Record { path: path.clone(), message: e.to_string() })
    }

    /// Writes it into `dir`.
    ///
    /// # Errors
    /// A record that cannot be written.
    pub fn write(&self, dir: &Path) -> Result<(), FolderError> {
        let path = dir.join(RECORD);
        let text =
            ron::ser::to_string_pretty(self, ron::ser::PrettyConfig::default()).map_err(FolderError::RecordText)?;
        let comment =
            "// Written by `nekton sweep`; a rerun with the same scene and values resumes, skipping the points done.";
        Ok(std::fs::write(&path, format!("{comment}\n{text}\n")).map_err(file("write", &path))?)
    }
}

/// What a shard or a whole sweep is called in messages.
fn slice_name(shard: Option<(usize, usize)>) -> String {
    shard.map_or_else(|| "the whole sweep".to_owned(), |(i, n)| format!("shard {i}/{n}"))
}

/// Whether a folder already holds any of a sweep's files.
pub fn holds_results(dir: &Path) -> bool {
    [RECORD, CSV, JSONL].iter().any(|name| dir.join(name).exists())
}

/// Splits a results.csv line into its cells (quoted cells may hold commas).
pub fn cells(line: &str) -> Vec<String> {
    let (mut out, mut cell, mut quoted, mut chars) = (Vec::new(), String::new(), false, line.chars().peekable());
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cell)),
            c => cell.push(c),
        }
    }
    out.push(cell);
    out
}

/// The point of a results.csv row (its first cell).
pub fn point_of(line: &str) -> Option<usize> {
    line.split(',').next()?.parse().ok()
}

/// The two result files, written as points finish.
pub struct Results {
    csv: BufWriter<File>,
    jsonl: BufWriter<File>,
}

/// A sweep's folder checked ([`Results::check`]), not written yet.
pub struct Opening<'a> {
    dir: &'a Path,
    record: &'a Record,
    /// results.csv's header.
    header: String,
    /// The points done, when the folder holds this sweep already (`None`: a new folder).
    done: Option<BTreeSet<usize>>,
}

impl Opening<'_> {
    /// The points the folder holds already.
    #[must_use]
    pub fn done(&self) -> BTreeSet<usize> {
        self.done.clone().unwrap_or_default()
    }

    /// Makes the folder and its result files through `outputs` (the record too, for a new folder),
    /// then writes the record and results.csv's header where they are missing.
    ///
    /// # Errors
    /// A folder or file that cannot be made or written.
    pub fn open(self, outputs: &mut Outputs) -> Result<Results, FolderError> {
        let Opening { dir, record, header, done } = self;
        let csv = dir.join(CSV);
        outputs.folder(dir)?;
        let fresh = std::fs::metadata(&csv).map_or(true, |m| m.len() == 0);
        let names: &[&str] = if done.is_none() { &[RECORD, CSV, JSONL] } else { &[CSV, JSONL] };
        for name in names {
            outputs.file(&dir.join(name))?;
        }
        if done.is_none() {
            record.write(dir)?;
        }
        let mut results = Results { csv: append(&csv)?, jsonl: append(&dir.join(JSONL))? };
        if fresh {
            writeln!(results.csv, "{header}").map_err(file("write", &csv))?;
        }
        Ok(results)
    }
}

/// A file opened to append, made if missing.
fn append(path: &Path) -> Result<BufWriter<File>, FolderError> {
    Ok(std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map(BufWriter::new)
        .map_err(file("open", path))?)
}

/// The header of results.csv for these swept paths.
#[must_use]
pub fn header(paths: &[String]) -> String {
    let swept: Vec<String> = paths.iter().map(|p| field(p)).collect();
    format!("point,{},{COLUMNS}", swept.join(","))
}

impl Results {
    /// Reads what the folder holds of this sweep, writing nothing: new, or, for the same sweep and
    /// slice, the points already done. A folder of another sweep or slice is refused.
    ///
    /// # Errors
    /// A folder of another sweep, slice or version, or of results of unknown origin.
    pub fn check<'a>(dir: &'a Path, record: &'a Record, paths: &[String]) -> Result<Opening<'a>, FolderError> {
        let header = header(paths);
        let done = if dir.join(RECORD).exists() {
            let found = Record::read(dir)?;
            if found.key != record.key {
                return Err(FolderError::Taken(format!(
                    "{} holds the results of another sweep (another scene or other values)",
                    dir.display()
                )));
            }
            if found.shard != record.shard {
                return Err(FolderError::Taken(format!(
                    "{} holds {} of this sweep, not {}",
                    dir.display(),
                    slice_name(found.shard),
                    slice_name(record.shard)
                )));
            }
            let csv = dir.join(CSV);
            let text = std::fs::read_to_string(&csv).unwrap_or_default();
            if let Some(found) = text.lines().next()
                && found != header
            {
                return Err(FolderError::Taken(format!(
                    "{} has other columns than this version of nekton writes (an older version made it)",
                    csv.display()
                )));
            }
            Some(text.lines().skip(1).filter_map(point_of).collect())
        } else if holds_results(dir) {
            return Err(FolderError::Taken(format!("{} already holds results of unknown origin", dir.display())));
        } else {
            None
        };
        Ok(Opening { dir, record, header, done })
    }

    /// Makes a folder for results made whole at once (a merge) through `outputs`: the folder and
    /// its two result files, and checks that its record can be written. A folder that holds
    /// results already is refused.
    ///
    /// # Errors
    /// A folder that holds results, or outputs that cannot be made.
    pub fn reserve(dir: &Path, outputs: &mut Outputs) -> Result<(), FolderError> {
        if holds_results(dir) {
            return Err(FolderError::Taken(format!("{} already holds results", dir.display())));
        }
        outputs.folder(dir)?;
        outputs.file(&dir.join(CSV))?;
        outputs.file(&dir.join(JSONL))?;
        Outputs::check_file(&dir.join(RECORD))?;
        Ok(())
    }

    /// Writes a folder's results made whole at once ([`Results::reserve`] first): its header and
    /// rows, then its record (last, so that a folder with a record has all its rows).
    ///
    /// # Errors
    /// A file that cannot be made or written.
    pub fn create(
        dir: &Path,
        record: &Record,
        header: &str,
        csv_rows: &[&str],
        json_rows: &[&str],
    ) -> Result<(), FolderError> {
        let write = |name: &str, lines: &mut dyn Iterator<Item = &str>| -> Result<(), FolderError> {
            let path: PathBuf = dir.join(name);
            let mut out = BufWriter::new(File::create(&path).map_err(file("make", &path))?);
            for line in lines {
                writeln!(out, "{line}").map_err(file("write", &path))?;
            }
            Ok(out.flush().map_err(file("write", &path))?)
        };
        write(CSV, &mut std::iter::once(header).chain(csv_rows.iter().copied()))?;
        write(JSONL, &mut json_rows.iter().copied())?;
        record.write(dir)
    }

    /// The point's rows: one per robot (one without a robot if it never built).
    ///
    /// # Errors
    /// A row that cannot be written.
    pub fn write(&mut self, point: &[Assignment], r: &PointResult) -> std::io::Result<()> {
        let status = if r.failure.is_some() { "failed" } else { "ok" };
        let message = r.failure.clone().unwrap_or_default();
        let values: Vec<String> = point.iter().map(|a| field(&a.value)).collect();
        let rows: Vec<Option<&nekton_core::RobotSummary>> =
            if r.summaries.is_empty() { vec![None] } else { r.summaries.iter().map(Some).collect() };
        for s in rows {
            let cells = [
                s.map_or_else(String::new, |s| s.name.clone()),
                status.to_owned(),
                number(s.map(|s| s.forward_speed)),
                number(s.map(|s| s.body_lengths_per_second)),
                number(s.and_then(|s| s.strouhal)),
                number(s.and_then(|s| s.amplitude_ratio)),
                number(s.and_then(|s| s.reynolds)),
                number(s.and_then(|s| s.stride_length)),
                number(s.map(|s| s.mean_positive_power)),
                number(s.and_then(|s| s.energy_per_metre)),
                number(s.and_then(|s| s.cost_of_transport)),
                number(s.and_then(|s| s.tow_force)),
                format!("{:.3}", r.wall_seconds),
                field(&message),
            ];
            writeln!(self.csv, "{},{},{}", r.index, values.join(","), cells.join(","))?;
            let set: serde_json::Map<String, serde_json::Value> =
                point.iter().map(|a| (a.path.clone(), serde_json::Value::String(a.value.clone()))).collect();
            let row = serde_json::json!({
                "point": r.index,
                "set": set,
                "robot": s.map(|s| s.name.clone()),
                "status": status,
                "U": s.map(|s| s.forward_speed),
                "BL_per_s": s.map(|s| s.body_lengths_per_second),
                "St": s.and_then(|s| s.strouhal),
                "A_over_L": s.and_then(|s| s.amplitude_ratio),
                "Re": s.and_then(|s| s.reynolds),
                "stride_length": s.and_then(|s| s.stride_length),
                "P_plus": s.map(|s| s.mean_positive_power),
                "E_plus_per_m": s.and_then(|s| s.energy_per_metre),
                "COT": s.and_then(|s| s.cost_of_transport),
                "tow_force": s.and_then(|s| s.tow_force),
                "wall_s": r.wall_seconds,
                "message": r.failure,
            });
            writeln!(self.jsonl, "{row}")?;
        }
        self.csv.flush()?;
        self.jsonl.flush()
    }
}
