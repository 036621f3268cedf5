//! `nekton sweep ... --slurm N`: the sweep as a Slurm job array of N shards (`--shard I/N`, one per
//! array task, each into `DIR/shards/I`) and a merge job that joins them into `DIR`; with
//! `--submit`, both submitted, the merge after every shard has ended (`afterany`, so that a shard
//! with a diverged point, which exits 1, does not hold the merge back; the merge itself refuses
//! shards that lack points).

use super::SweepArgs;
use crate::CliError;
use crate::slurm::{self, quoted};
use anyhow::{Context, Result, bail};
use nekton_run::MAX_SHARDS;
use nekton_run::sweep_folder as folder;
use std::path::Path;

/// The array script's file name.
const SWEEP_SCRIPT: &str = "sweep.sbatch";
/// The merge script's file name.
const MERGE_SCRIPT: &str = "merge.sbatch";
/// Both scripts' file names.
pub(super) const SCRIPTS: [&str; 2] = [SWEEP_SCRIPT, MERGE_SCRIPT];

/// Checks the job's settings before anything is written.
fn check(args: &SweepArgs, shards: usize, points: usize) -> Result<()> {
    if !(1..=MAX_SHARDS).contains(&shards) {
        bail!("--slurm {shards}: expected between 1 and {MAX_SHARDS} shards");
    }
    if shards > points {
        bail!("--slurm {shards}: the sweep has {points} points, fewer than the shards; give at most {points}");
    }
    slurm::check_options(args.job.cpus_per_task, &args.job.sbatch)
}

/// The two scripts' text: the job array's and the merge's.
fn scripts(args: &SweepArgs, shards: usize, scene: &Path, dir: &Path) -> Result<(String, String)> {
    let (binary, shown) = (slurm::this_binary()?, dir.display());
    let extra = slurm::extra_lines(&args.job.sbatch);
    let mut sweep = format!("{binary} sweep {}", quoted(&scene.to_string_lossy()));
    for set in &args.set {
        sweep.push_str(&format!(" --set {}", quoted(set)));
    }
    if args.zip {
        sweep.push_str(" --zip");
    }
    if args.csv {
        sweep.push_str(" --csv");
    }
    if let Some(hz) = args.record_hz {
        sweep.push_str(&format!(" --record-hz {hz}"));
    }
    if args.forces {
        sweep.push_str(" --forces");
    }
    let job = slurm::ArrayJob {
        name: "nekton-sweep",
        tasks: shards,
        cpus: args.job.cpus_per_task,
        dir,
        output: "shard",
        extra: &extra,
        command: &sweep,
    };
    let array = format!(
        "#!/bin/bash\n\
         # Written by `nekton sweep --slurm {shards}`: the sweep as a job array, shard I of {shards} into\n\
         # {shown}/shards/I. Submit it, then the merge after it:\n\
         #   job=$(sbatch --parsable {shown}/{SWEEP_SCRIPT})\n\
         #   sbatch --dependency=afterany:$job {shown}/{MERGE_SCRIPT}\n\
         # (`--submit` does both). A shard that stopped resumes where it was when run again.\n\
         {body}",
        body = job.body(),
    );
    let merge = format!(
        "#!/bin/bash\n\
         # Written by `nekton sweep --slurm {shards}`: joins the {shards} shards in {shown}/shards into {shown}.\n\
         #SBATCH --job-name=nekton-merge\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --output={shown}/slurm/merge-%j.out\n\
         {extra}\
         set -euo pipefail\n\
         exec {binary} sweep merge {}* --out {}\n",
        quoted(&format!("{}/shards/", dir.to_string_lossy())),
        quoted(&dir.to_string_lossy()),
    );
    Ok((array, merge))
}

/// Writes (and with `--submit`, submits) the scripts; returns what to tell the user.
fn slurm(args: &SweepArgs, shards: usize, scene: &Path, out: &Path, points: usize) -> Result<String> {
    check(args, shards, points)?;
    let scene = scene.canonicalize().with_context(|| format!("cannot find {}", scene.display()))?;
    let dir = slurm::job_folder(out, folder::holds_results)?;
    let (array, merge) = scripts(args, shards, &scene, &dir)?;
    let job = slurm::Job {
        dir: &dir,
        array: (SWEEP_SCRIPT, array),
        merge: (MERGE_SCRIPT, merge),
        what: "sweep",
        holds: format!("{points} points in {shards} shards"),
        results: dir.join(folder::CSV),
    };
    slurm::write_and_submit(&job, args.job.submit)
}

/// `nekton sweep ... --slurm N`.
pub(crate) fn command(
    args: &SweepArgs,
    shards: usize,
    scene: &Path,
    out: &Path,
    points: usize,
) -> Result<(), CliError> {
    let said = slurm(args, shards, scene, out, points)?;
    out!("{said}");
    Ok(())
}
