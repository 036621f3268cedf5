//! `nekton sweep ... --slurm N`: the sweep as a Slurm job array of N shards (`--shard I/N`, one per
//! array task, each into `DIR/shards/I`) and a merge job that joins them into `DIR`; with
//! `--submit`, both submitted, the merge after every shard has ended (`afterany`, so that a shard
//! with a diverged point, which exits 1, does not hold the merge back; the merge itself refuses
//! shards that lack points).

use super::folder;
use crate::args::SweepArgs;
use crate::slurm::{self, quoted};
use crate::{EXIT_BAD_INPUT, report};
use anyhow::{Context, Result, bail};
use nekton_run::MAX_SHARDS;
use std::path::Path;
use std::process::ExitCode;

/// The array script's file name.
const SWEEP_SCRIPT: &str = "sweep.sbatch";
/// The merge script's file name.
const MERGE_SCRIPT: &str = "merge.sbatch";

/// Checks the job's settings before anything is written.
fn check(args: &SweepArgs, shards: usize, points: usize) -> Result<()> {
    if !(1..=MAX_SHARDS).contains(&shards) {
        bail!("--slurm {shards}: expected between 1 and {MAX_SHARDS} shards");
    }
    if shards > points {
        bail!("--slurm {shards}: the sweep has {points} points, fewer than the shards; give at most {points}");
    }
    slurm::check_options(args.cpus_per_task, &args.sbatch)
}

/// The two scripts' text: the job array's and the merge's.
fn scripts(args: &SweepArgs, shards: usize, scene: &Path, dir: &Path) -> Result<(String, String)> {
    let (binary, shown) = (slurm::this_binary()?, dir.display());
    let extra = slurm::extra_lines(&args.sbatch);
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
    let array = format!(
        "#!/bin/bash\n\
         # Written by `nekton sweep --slurm {shards}`: the sweep as a job array, shard I of {shards} into\n\
         # {shown}/shards/I. Submit it, then the merge after it:\n\
         #   job=$(sbatch --parsable {shown}/{SWEEP_SCRIPT})\n\
         #   sbatch --dependency=afterany:$job {shown}/{MERGE_SCRIPT}\n\
         # (`--submit` does both). A shard that stopped resumes where it was when run again.\n\
         #SBATCH --job-name=nekton-sweep\n\
         #SBATCH --array=1-{shards}\n\
         #SBATCH --cpus-per-task={cpus}\n\
         #SBATCH --output={shown}/slurm/shard-%a.out\n\
         {extra}\
         set -euo pipefail\n\
         export RAYON_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-1}}\"\n\
         exec {sweep} --shard \"${{SLURM_ARRAY_TASK_ID}}/{shards}\" --out {}\"${{SLURM_ARRAY_TASK_ID}}\" --quiet\n",
        quoted(&format!("{}/shards/", dir.to_string_lossy())),
        cpus = args.cpus_per_task,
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
    let (array_path, merge_path) = (dir.join(SWEEP_SCRIPT), dir.join(MERGE_SCRIPT));
    if args.submit && array_path.exists() {
        // Its jobs may be queued or running: a second array would write the same shards' folders.
        bail!(
            "{} already holds this sweep's job scripts, perhaps submitted: check `squeue`, then submit them by hand \
             (job=$(sbatch --parsable {}); sbatch --dependency=afterany:$job {}) or give another --out",
            dir.display(),
            array_path.display(),
            merge_path.display()
        );
    }
    slurm::write_script(&array_path, &array, "sweep")?;
    slurm::write_script(&merge_path, &merge, "sweep")?;
    if !args.submit {
        return Ok(format!(
            "wrote {} ({points} points in {shards} shards) and {}; submit them with\n  job=$(sbatch --parsable {})\n  \
             sbatch --dependency=afterany:$job {}",
            array_path.display(),
            merge_path.display(),
            array_path.display(),
            merge_path.display()
        ));
    }
    let written = |e: anyhow::Error| {
        e.context(format!("the scripts are written in {}: submit them where Slurm runs", dir.display()))
    };
    let job = slurm::submit(&array_path, None).map_err(written)?;
    let merge_job = slurm::submit(&merge_path, Some(&job)).map_err(written)?;
    Ok(format!(
        "submitted job array {job} ({points} points in {shards} shards) and merge job {merge_job}; when they end, the \
         results are in {} (squeue -j {job},{merge_job} shows them)",
        dir.join(folder::CSV).display()
    ))
}

/// `nekton sweep ... --slurm N`.
pub(crate) fn command(args: &SweepArgs, shards: usize, scene: &Path, out: &Path, points: usize) -> ExitCode {
    match slurm(args, shards, scene, out, points) {
        Ok(said) => {
            out!("{said}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            report(&e);
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}
