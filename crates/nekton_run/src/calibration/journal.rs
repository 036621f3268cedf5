//! A calibration's evaluations, `DIR/evaluations.csv`: every point run and its error, appended
//! (and flushed) as each finishes, the first the start's (the scene at its written values). A
//! point's error depends only on the scene, the target, the fitted paths and the objective, which
//! the journal's key names; so a rerun with the same ones replays the points it holds instead of
//! running them, and a seeded optimiser, asking for the same points again, carries on bit for bit
//! where the interrupted run stopped (with any optimiser, seed or budget, the points it holds are
//! reused).

use crate::file_error::{FileError, file};
use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use thiserror::Error;

/// Why a journal cannot be opened or written.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum JournalError {
    /// A file that cannot be read, made, opened or written.
    #[error(transparent)]
    File(#[from] FileError),
    /// The folder holds another calibration's journal. The message names the command line's
    /// `--out`, the flag that gives the folder.
    #[error(
        "{} holds the evaluations of another calibration (another scene, target, fitted paths or objective): use another --out, or remove it",
        path.display()
    )]
    Another {
        /// The journal's file.
        path: PathBuf,
    },
    /// A thread writing to it panicked.
    #[error("the journal's writer is poisoned")]
    Poisoned,
}

/// The journal's file name.
pub const JOURNAL: &str = "evaluations.csv";

/// The error recorded for a point that could not be run (it diverged, or its scene did not
/// load): worse than any error, and finite, so that every minimiser can rank it.
pub const FAILED: f64 = 1e300;

/// One evaluated point.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// Its values.
    pub x: Vec<f64>,
    /// Its error ([`FAILED`] if it could not be run).
    pub error: f64,
    /// Each term's error, unweighted ([`FAILED`] each if it could not be run).
    pub terms: Vec<f64>,
}

/// The journal: what it held when opened, and the file it appends to.
pub struct Journal {
    path: PathBuf,
    cached: HashMap<Vec<u64>, (f64, Vec<f64>)>,
    entries: Mutex<Vec<Entry>>,
    writer: Mutex<BufWriter<File>>,
    /// How many of its entries it was opened with.
    pub replayed: usize,
    /// The lines it dropped when opened (by line number, from 1): cut short by an interruption,
    /// their points run again.
    pub incomplete: Vec<usize>,
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

impl Journal {
    /// Opens `dir`'s journal for the calibration `key` of `paths` and the objective's `terms`
    /// (making it if missing).
    ///
    /// # Errors
    /// The folder holds another calibration's journal, or the file cannot be read or written.
    pub fn open(dir: &Path, key: &str, paths: &[String], terms: &[String]) -> Result<Self, JournalError> {
        let path = dir.join(JOURNAL);
        let first = format!("# nekton calibrate journal {key}");
        let header = format!("{},error,{},status", paths.join(","), terms.join(","));
        let numbers_per_line = paths.len() + 1 + terms.len();
        let (mut entries, mut incomplete) = (Vec::new(), Vec::new());
        if path.exists() {
            let text = std::fs::read_to_string(&path).map_err(file("read", &path))?;
            let mut lines = text.lines();
            if lines.next() != Some(first.as_str()) || lines.next() != Some(header.as_str()) {
                return Err(JournalError::Another { path });
            }
            for (n, line) in lines.enumerate() {
                let cells: Vec<&str> = line.splitn(numbers_per_line + 1, ',').collect();
                let numbers: Option<Vec<f64>> = cells.iter().take(numbers_per_line).map(|c| c.parse().ok()).collect();
                // A line cut short by an interruption is dropped: its point runs again.
                let Some(numbers) =
                    numbers.filter(|n| n.len() == numbers_per_line && cells.len() == numbers_per_line + 1)
                else {
                    incomplete.push(n + 3);
                    continue;
                };
                let n = paths.len();
                entries.push(Entry { x: numbers[..n].to_vec(), error: numbers[n], terms: numbers[n + 1..].to_vec() });
            }
        }
        let new = !path.exists();
        let opened = OpenOptions::new().create(true).append(true).open(&path).map_err(file("open", &path))?;
        let mut writer = BufWriter::new(opened);
        if new {
            writeln!(writer, "{first}\n{header}").and_then(|()| writer.flush()).map_err(file("write", &path))?;
        }
        let cached = entries.iter().map(|e| (bits(&e.x), (e.error, e.terms.clone()))).collect();
        let replayed = entries.len();
        Ok(Self { path, cached, entries: Mutex::new(entries), writer: Mutex::new(writer), replayed, incomplete })
    }

    /// The error and the terms' errors the journal holds for `x`, if it holds it.
    #[must_use]
    pub fn cached(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        self.cached.get(&bits(x)).cloned()
    }

    /// Records a point's error, and why it failed if it did.
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn record(&self, x: &[f64], (error, terms): (f64, &[f64]), failure: Option<&str>) -> Result<(), JournalError> {
        let values: Vec<String> = x.iter().chain([error].iter()).chain(terms).map(|v| format!("{v:?}")).collect();
        let status = failure.map_or_else(|| "ok".to_owned(), |f| format!("failed: {}", f.replace(['\n', '\r'], " ")));
        if let Ok(mut entries) = self.entries.lock() {
            entries.push(Entry { x: x.to_vec(), error, terms: terms.to_vec() });
        }
        let mut writer = self.writer.lock().map_err(|_| JournalError::Poisoned)?;
        writeln!(writer, "{},{status}", values.join(","))
            .and_then(|()| writer.flush())
            .map_err(file("write", &self.path))?;
        Ok(())
    }

    /// Every entry, in the order recorded.
    #[must_use]
    pub fn entries(&self) -> Vec<Entry> {
        self.entries.lock().map(|e| e.clone()).unwrap_or_default()
    }
}
