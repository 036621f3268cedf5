//! `nekton sweep merge`: the folders of a sweep's shards joined into one, as if the sweep had run
//! in one process: its record says the whole sweep (so that a rerun there finds every point done),
//! its rows are in point order.

use crate::CliError;
use crate::args::MergeArgs;
use anyhow::{Result, anyhow, bail};
use nekton_run::sweep_folder::{self as folder, Record, Results};
use nekton_run::{OutputError, Outputs, Written};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One shard's folder, read.
struct ShardFolder {
    /// Its record.
    record: Record,
    /// Its results.csv header.
    header: String,
    /// Its results.csv rows, each with its point.
    csv: Vec<(usize, String)>,
    /// Its results.jsonl rows, each with its point.
    jsonl: Vec<(usize, String)>,
}

/// Points listed for a message: the first few, then how many more.
fn listed(points: &[usize]) -> String {
    let shown: Vec<String> = points.iter().take(10).map(usize::to_string).collect();
    let more = points.len().saturating_sub(10);
    if more > 0 { format!("{} and {more} more", shown.join(", ")) } else { shown.join(", ") }
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| anyhow!("cannot read {}: {e}", path.display()))
}

/// Reads a shard's folder: its record and its rows, checking that every row is a point of its
/// shard.
fn read(dir: &Path) -> Result<ShardFolder> {
    let record = Record::read(dir)?;
    let Some(shard) = record.shard() else {
        bail!("{} is not a shard's folder (its sweep ran without --shard)", dir.display());
    };
    let Some(total) = record.points else {
        bail!("{}: its {} does not say how many points the sweep has", dir.display(), folder::RECORD);
    };
    let csv_path = dir.join(folder::CSV);
    let csv_text = read_text(&csv_path)?;
    let mut lines = csv_text.lines();
    let header = lines.next().ok_or_else(|| anyhow!("{} is empty", csv_path.display()))?.to_owned();
    let mut csv = Vec::new();
    for (n, line) in lines.enumerate().filter(|(_, l)| !l.is_empty()) {
        let point = folder::point_of(line)
            .filter(|&p| p < total && shard.holds(p))
            .ok_or_else(|| anyhow!("{}:{}: not a row of a point of shard {shard}", csv_path.display(), n + 2))?;
        csv.push((point, line.to_owned()));
    }
    let jsonl_path = dir.join(folder::JSONL);
    let mut jsonl = Vec::new();
    for (n, line) in read_text(&jsonl_path)?.lines().enumerate().filter(|(_, l)| !l.is_empty()) {
        let point = serde_json::from_str::<serde_json::Value>(line)
            .ok()
            .and_then(|row| row.get("point")?.as_u64())
            .and_then(|p| usize::try_from(p).ok())
            .filter(|&p| p < total && shard.holds(p))
            .ok_or_else(|| anyhow!("{}:{}: not a row of a point of shard {shard}", jsonl_path.display(), n + 1))?;
        jsonl.push((point, line.to_owned()));
    }
    Ok(ShardFolder { record, header, csv, jsonl })
}

/// Checks that the shards are every slice of one sweep, each once, each with all its points.
fn check(dirs: &[&Path], shards: &[ShardFolder]) -> Result<usize> {
    let first = &shards[0].record;
    let (Some((_, count)), Some(total)) = (first.shard, first.points) else {
        bail!("{} is not a shard's folder", dirs[0].display());
    };
    let mut seen: BTreeMap<usize, &Path> = BTreeMap::new();
    for (dir, shard) in dirs.iter().zip(shards) {
        let r = &shard.record;
        if r.key != first.key || r.points != first.points {
            bail!("{} and {} hold different sweeps (another scene or other values)", dirs[0].display(), dir.display());
        }
        if shard.header != shards[0].header {
            bail!("{} and {} have different results.csv columns", dirs[0].display(), dir.display());
        }
        let Some((index, n)) = r.shard.filter(|&(_, n)| n == count) else {
            bail!("{} is a slice of another split than {} (of {count} shards)", dir.display(), dirs[0].display());
        };
        if let Some(other) = seen.insert(index, dir) {
            bail!("{} and {} both hold shard {index}/{n}", other.display(), dir.display());
        }
        let done: std::collections::BTreeSet<usize> = shard.csv.iter().map(|r| r.0).collect();
        let holder = r.shard().map(|s| (0..total).filter(move |&p| s.holds(p)));
        let missing: Vec<usize> = holder.into_iter().flatten().filter(|p| !done.contains(p)).collect();
        if !missing.is_empty() {
            bail!(
                "{} (shard {index}/{n}) lacks points {}: run its command again to finish it (it resumes)",
                dir.display(),
                listed(&missing)
            );
        }
    }
    let absent: Vec<String> = (1..=count).filter(|i| !seen.contains_key(i)).map(|i| format!("{i}/{count}")).collect();
    if !absent.is_empty() {
        bail!("missing shards: {}; give every shard's folder", absent.join(", "));
    }
    Ok(total)
}

/// A shard's time series (`points/<point>/*.csv`, from `--csv`) and where each goes in `out/points`.
fn series(dir: &Path, out: &Path) -> Result<Vec<(PathBuf, PathBuf)>> {
    let points = dir.join("points");
    let Ok(entries) = std::fs::read_dir(&points) else { return Ok(Vec::new()) };
    let cannot = |path: &Path, e: std::io::Error| anyhow!("cannot read {}: {e}", path.display());
    let mut copies = Vec::new();
    for entry in entries {
        let from = entry.map_err(|e| cannot(&points, e))?.path();
        let to = out.join("points").join(from.file_name().unwrap_or_default());
        for file in std::fs::read_dir(&from).map_err(|e| cannot(&from, e))? {
            let file = file.map_err(|e| cannot(&from, e))?.path();
            let target = to.join(file.file_name().unwrap_or_default());
            copies.push((file, target));
        }
    }
    Ok(copies)
}

/// What a merge reads (every shard's record, results and time series) and writes (the merged
/// record and results, and the copies of the time series), checked before anything is made.
fn check_files(dirs: &[&Path], copies: &[(PathBuf, PathBuf)], out: &Path) -> Result<(), OutputError> {
    let names = [folder::RECORD, folder::CSV, folder::JSONL];
    let mut inputs: Vec<PathBuf> = dirs.iter().flat_map(|d| names.map(|n| d.join(n))).collect();
    inputs.extend(copies.iter().map(|(from, _)| from.clone()));
    let mut files: Vec<PathBuf> = names.iter().map(|n| out.join(n)).collect();
    files.extend(copies.iter().map(|(_, to)| to.clone()));
    Outputs::check_apart(&[Written { flag: "--out", files }], &inputs)
}

/// Joins the shards' folders into `args.out`.
fn merge(args: &MergeArgs) -> Result<(usize, usize)> {
    let dirs: Vec<&Path> = args.dirs.iter().map(std::path::PathBuf::as_path).collect();
    let shards = dirs.iter().map(|d| read(d)).collect::<Result<Vec<_>>>()?;
    let total = check(&dirs, &shards)?;
    let in_order = |rows: fn(&ShardFolder) -> &Vec<(usize, String)>| {
        let mut all: Vec<&(usize, String)> = shards.iter().flat_map(rows).collect();
        all.sort_by_key(|r| r.0);
        all.into_iter().map(|r| r.1.as_str()).collect::<Vec<&str>>()
    };
    let (csv, jsonl) = (in_order(|s| &s.csv), in_order(|s| &s.jsonl));
    let status = folder::cells(&shards[0].header).iter().position(|c| c == "status");
    let failed =
        csv.iter().filter(|l| status.and_then(|i| folder::cells(l).get(i).cloned()).as_deref() == Some("failed"));
    let failed = failed.filter_map(|l| folder::point_of(l)).collect::<std::collections::BTreeSet<usize>>().len();
    let mut record = shards[0].record.clone();
    record.shard = None;
    record.command = std::env::args().collect::<Vec<_>>().join(" ");
    record.merged_from = dirs.iter().map(|d| d.to_string_lossy().into_owned()).collect();
    // Every output is made before any is written; until `keep`, a refusal removes what was made.
    let copies = dirs.iter().map(|d| series(d, &args.out)).collect::<Result<Vec<_>>>()?.concat();
    check_files(&dirs, &copies, &args.out)?;
    let mut outputs = Outputs::new();
    Results::reserve(&args.out, &mut outputs)?;
    for (_, to) in &copies {
        outputs.file(to)?;
    }
    for (from, to) in &copies {
        std::fs::copy(from, to).map_err(|e| anyhow!("cannot copy {}: {e}", from.display()))?;
    }
    Results::create(&args.out, &record, &shards[0].header, &csv, &jsonl)?;
    outputs.keep();
    Ok((total, failed))
}

/// `nekton sweep merge`.
pub(crate) fn command(args: &MergeArgs) -> Result<(), CliError> {
    let (points, failed) = merge(args)?;
    out!(
        "merged {} shards: {points} points, {failed} failed; results in {}",
        args.dirs.len(),
        args.out.join(folder::CSV).display()
    );
    Ok(())
}
