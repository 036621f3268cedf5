//! `nekton calibrate ... --slurm N`: the calibration as a Slurm job array of N restarts
//! (`--shard I/N`, each from its own seed, into `DIR/shards/I`) and a merge job that keeps the best
//! in `DIR`; with `--submit`, both submitted, the merge after every restart has ended.

use super::CalibrateArgs;
use super::report::RESULT;
use crate::slurm::{self, quoted};
use anyhow::{Context, Result, bail};
use clap::ValueEnum;
use nekton_run::MAX_SHARDS;
use std::path::Path;

/// The array script's file name.
const CALIBRATE_SCRIPT: &str = "calibrate.sbatch";
/// The merge script's file name.
const MERGE_SCRIPT: &str = "merge.sbatch";
/// Both scripts' file names.
pub(super) const SCRIPTS: [&str; 2] = [CALIBRATE_SCRIPT, MERGE_SCRIPT];

/// A value enum's name on the command line.
fn name_of(value: &impl ValueEnum) -> String {
    value.to_possible_value().map(|v| v.get_name().to_owned()).unwrap_or_default()
}

/// The command one restart runs, without its `--shard` and `--out`.
fn restart_command(args: &CalibrateArgs, binary: &str, scene: &Path, target: &Path) -> String {
    let mut command = format!(
        "{binary} calibrate {} --target {}",
        quoted(&scene.to_string_lossy()),
        quoted(&target.to_string_lossy())
    );
    for fit in &args.fit {
        command.push_str(&format!(" --fit {}", quoted(fit)));
    }
    if let Some(robot) = &args.robot {
        command.push_str(&format!(" --robot {}", quoted(robot)));
    }
    command.push_str(&format!(" --objective {}", name_of(&args.objective)));
    for weight in &args.weights {
        command.push_str(&format!(" --weights {}", quoted(weight)));
    }
    command.push_str(&format!(" --align {}", name_of(&args.align)));
    // Each only as given: they are refused where they have no effect.
    if let Some(offset) = args.max_offset {
        command.push_str(&format!(" --max-offset {offset:?}"));
    }
    if let Some(window) = args.window {
        command.push_str(&format!(" --window {window:?}"));
    }
    command.push_str(&format!(" --optimiser {} --seed {}", name_of(&args.optimiser), args.seed));
    if let Some(budget) = args.budget {
        command.push_str(&format!(" --budget {budget}"));
    }
    if args.pareto {
        command.push_str(" --pareto");
    }
    command
}

/// The two scripts' text: the job array's and the merge's.
fn scripts(args: &CalibrateArgs, restarts: usize, dir: &Path) -> Result<(String, String)> {
    let scene = args.scene().canonicalize().with_context(|| format!("cannot find {}", args.scene().display()))?;
    let target = args.target().canonicalize().with_context(|| format!("cannot find {}", args.target().display()))?;
    let binary = slurm::this_binary()?;
    let shown = dir.display();
    let extra = slurm::extra_lines(&args.job.sbatch);
    let shards = quoted(&format!("{}/shards/", dir.to_string_lossy()));
    let command = restart_command(args, &binary, &scene, &target);
    let job = slurm::ArrayJob {
        name: "nekton-calibrate",
        tasks: restarts,
        cpus: args.job.cpus_per_task,
        dir,
        output: "restart",
        extra: &extra,
        command: &command,
    };
    let array = format!(
        "#!/bin/bash\n\
         # Written by `nekton calibrate --slurm {restarts}`: the calibration as a job array of {restarts}\n\
         # restarts (restart I from seed {seed} + I - 1) into {shown}/shards/I. Submit it, then the merge:\n\
         #   job=$(sbatch --parsable {shown}/{CALIBRATE_SCRIPT})\n\
         #   sbatch --dependency=afterany:$job {shown}/{MERGE_SCRIPT}\n\
         # (`--submit` does both). A restart that stopped resumes from its journal when run again.\n\
         {body}",
        seed = args.seed,
        body = job.body(),
    );
    let merge = format!(
        "#!/bin/bash\n\
         # Written by `nekton calibrate --slurm {restarts}`: keeps the best of the restarts in {shown}/shards in {shown}.\n\
         #SBATCH --job-name=nekton-calibrate-merge\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --output={shown}/slurm/merge-%j.out\n\
         {extra}\
         set -euo pipefail\n\
         exec {binary} calibrate merge {shards}* --out {}\n",
        quoted(&dir.to_string_lossy()),
    );
    Ok((array, merge))
}

/// Writes (and with `--submit`, submits) the scripts, the calibration already checked; returns
/// what to tell the user.
pub(super) fn slurm(args: &CalibrateArgs, restarts: usize) -> Result<String> {
    if !(1..=MAX_SHARDS).contains(&restarts) {
        bail!("--slurm {restarts}: expected between 1 and {MAX_SHARDS} restarts");
    }
    slurm::check_options(args.job.cpus_per_task, &args.job.sbatch)?;
    let dir = slurm::job_folder(args.out(), |d| d.join(RESULT).exists())?;
    let (array, merge) = scripts(args, restarts, &dir)?;
    let job = slurm::Job {
        dir: &dir,
        array: (CALIBRATE_SCRIPT, array),
        merge: (MERGE_SCRIPT, merge),
        what: "calibration",
        holds: format!("{restarts} restarts"),
        results: dir.join("fitted.ron"),
    };
    slurm::write_and_submit(&job, args.job.submit)
}
