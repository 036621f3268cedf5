//! `nekton calibrate merge DIR... --out OUT`: keeps the best of a calibration's restarts
//! (`--shard I/N`). Every folder must hold a finished restart (its `result.csv`) of the same
//! calibration (the same journal key: scene, target, fitted paths, objective); the one of least
//! error has its fitted scene, report, figure and result copied into OUT, and `OUT/restarts.csv`
//! lists every restart, so that the spread of the fitted values across restarts shows.

use super::report::{RESULT, RESULT_HEADER};
use crate::args::MergeArgs;
use anyhow::{Context, Result, anyhow, bail};
use nekton_run::calibration::JOURNAL;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The merged list of restarts.
pub(super) const RESTARTS: &str = "restarts.csv";
/// The files a calibration writes at its end, which merge copies from the best restart (those it
/// has).
pub(super) const WRITTEN: [&str; 5] = ["fitted.ron", "report.md", "fit.png", RESULT, "pareto.csv"];

/// One finished restart.
struct Restart {
    dir: PathBuf,
    /// The journal's key line.
    key: String,
    /// The result's header (its fitted paths).
    header: String,
    /// Seed, evaluations and seconds as written.
    fields: [String; 3],
    error: f64,
    values: Vec<f64>,
}

/// Reads a restart's folder.
fn read(dir: &Path) -> Result<Restart> {
    let result = dir.join(RESULT);
    let text = std::fs::read_to_string(&result).map_err(|_| {
        anyhow!("{}: no {RESULT}, so its restart has not finished (run it again to resume it)", dir.display())
    })?;
    let mut lines = text.lines();
    let (Some(header), Some(row)) = (lines.next(), lines.next()) else {
        bail!("{}: expected a header and one row", result.display());
    };
    let paths = header
        .strip_prefix(RESULT_HEADER)
        .and_then(|rest| rest.strip_prefix(','))
        .ok_or_else(|| anyhow!("{}: expected the header to start `{RESULT_HEADER},`", result.display()))?;
    let cells: Vec<&str> = row.split(',').collect();
    let count = paths.split(',').count();
    if cells.len() != 4 + count {
        bail!("{}:2: expected {} cells, got {}", result.display(), 4 + count, cells.len());
    }
    let number = |k: usize| -> Result<f64> {
        cells[k].parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
            anyhow!("{}:2: cell {}: expected a finite number, got `{}`", result.display(), k + 1, cells[k])
        })
    };
    let error = number(3)?;
    let values = (4..cells.len()).map(number).collect::<Result<Vec<f64>>>()?;
    let journal = dir.join(JOURNAL);
    let key = std::fs::read_to_string(&journal)
        .ok()
        .and_then(|t| t.lines().next().map(str::to_owned))
        .ok_or_else(|| anyhow!("{}: cannot read its journal {}", dir.display(), journal.display()))?;
    let fields = [cells[0].to_owned(), cells[1].to_owned(), cells[2].to_owned()];
    Ok(Restart { dir: dir.to_path_buf(), key, header: header.to_owned(), fields, error, values })
}

/// What a merge reads (every restart's journal and the files its end wrote) and writes (the list
/// of restarts and the copies of the best's files), checked before anything is made.
fn check_files(restarts: &[Restart], copied: &[&str], out: &Path) -> Result<(), nekton_run::OutputError> {
    let read = || std::iter::once(JOURNAL).chain(WRITTEN);
    let inputs: Vec<PathBuf> = restarts.iter().flat_map(|r| read().map(move |name| r.dir.join(name))).collect();
    let files = std::iter::once(&RESTARTS).chain(copied).map(|name| out.join(name)).collect();
    nekton_run::Outputs::check_apart(&[nekton_run::Written { flag: "--out", files }], &inputs)
}

/// Reads and checks the restarts, copies the best, writes the list; returns what to tell the user.
fn merge(args: &MergeArgs) -> Result<String> {
    let restarts = args.dirs.iter().map(|d| read(d)).collect::<Result<Vec<Restart>>>()?;
    // Each folder once, under whatever name it is given (`r1`, `./r1`, a link to it).
    let resolved = restarts
        .iter()
        .map(|r| r.dir.canonicalize().with_context(|| format!("cannot resolve {}", r.dir.display())))
        .collect::<Result<Vec<PathBuf>>>()?;
    for (k, path) in resolved.iter().enumerate() {
        if let Some(before) = resolved[..k].iter().position(|p| p == path) {
            bail!(
                "{} and {} are the same restart folder: give each restart once",
                restarts[before].dir.display(),
                restarts[k].dir.display()
            );
        }
    }
    let first = restarts.first().ok_or_else(|| anyhow!("no restart folders given"))?;
    for r in &restarts[1..] {
        if r.key != first.key || r.header != first.header {
            bail!(
                "{} is a restart of another calibration than {} (their journals' keys or fitted paths differ)",
                r.dir.display(),
                first.dir.display()
            );
        }
    }
    let best = restarts
        .iter()
        .min_by(|a, b| a.error.total_cmp(&b.error))
        .ok_or_else(|| anyhow!("no restart folders given"))?;
    let out = &args.out;
    if out.join(RESTARTS).exists() {
        bail!("{} already holds merged restarts ({RESTARTS}): give another --out", out.display());
    }
    // The copies would replace a calibration's own files: one of the restarts', or another's.
    if let Ok(resolved_out) = out.canonicalize()
        && let Some(k) = resolved.iter().position(|p| *p == resolved_out)
    {
        bail!(
            "--out {} is the restart folder {}: the merge would replace its files; give another --out",
            out.display(),
            restarts[k].dir.display()
        );
    }
    if let Some(name) = [JOURNAL, RESULT].into_iter().find(|name| out.join(name).exists()) {
        bail!(
            "--out {} holds a calibration ({name}): the merge would replace its files; give another --out",
            out.display()
        );
    }
    // The folder, the list and every copy are made before any is written: a merge refused for
    // one of them leaves nothing behind.
    let copied: Vec<&str> = WRITTEN.into_iter().filter(|name| best.dir.join(name).exists()).collect();
    check_files(&restarts, &copied, out)?;
    let mut outputs = nekton_run::Outputs::new();
    outputs.folder(out)?;
    outputs.file(&out.join(RESTARTS))?;
    for name in &copied {
        outputs.file(&out.join(name))?;
    }
    outputs.keep();
    for name in copied {
        let from = best.dir.join(name);
        std::fs::copy(&from, out.join(name))
            .with_context(|| format!("cannot copy {} into {}", from.display(), out.display()))?;
    }
    let paths = first.header.split(',').skip(4).collect::<Vec<_>>();
    let mut list = format!("dir,best,{}\n", first.header);
    for r in &restarts {
        let values: Vec<String> = r.values.iter().map(|v| format!("{v:?}")).collect();
        let _ = writeln!(
            list,
            "{},{},{},{:?},{}",
            r.dir.display(),
            u8::from(std::ptr::eq(r, best)),
            r.fields.join(","),
            r.error,
            values.join(",")
        );
    }
    let list_path = out.join(RESTARTS);
    std::fs::write(&list_path, list).with_context(|| format!("cannot write {}", list_path.display()))?;
    let mut said = format!(
        "best of {} restarts: {} (seed {}), error {:.4e}; its fitted scene, report and figure copied into {}",
        restarts.len(),
        best.dir.display(),
        best.fields[0],
        best.error,
        out.display()
    );
    for (k, path) in paths.iter().enumerate() {
        let (lo, hi) = restarts
            .iter()
            .map(|r| r.values[k])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let _ = write!(said, "\n  {path} = {:?} (restarts from {lo:?} to {hi:?})", best.values[k]);
    }
    let _ = write!(said, "\nevery restart: {}", list_path.display());
    Ok(said)
}

/// `nekton calibrate merge`.
pub(super) fn command(args: &MergeArgs) -> Result<(), crate::CliError> {
    let said = merge(args)?;
    out!("{said}");
    Ok(())
}
