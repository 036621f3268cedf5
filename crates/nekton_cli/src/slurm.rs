//! What the Slurm scripts of `nekton sweep --slurm` and `nekton calibrate --slurm` share: the
//! checks of the job's options, shell quoting, the job folder, writing a script without replacing
//! another, and submitting with `sbatch`.

use anyhow::{Context, Result, anyhow, bail};
use nekton_run::Outputs;
use std::path::{Path, PathBuf};

/// Most cores one array task may ask for.
const MAX_CPUS_PER_TASK: usize = 1024;
/// Longest `--sbatch` option.
const MAX_OPTION_LEN: usize = 200;

/// `text` quoted for a POSIX shell.
pub(crate) fn quoted(text: &str) -> String {
    format!("'{}'", text.replace('\'', "'\\''"))
}

/// Checks `--cpus-per-task` and every `--sbatch` option before anything is written.
pub(crate) fn check_options(cpus_per_task: usize, sbatch: &[String]) -> Result<()> {
    if !(1..=MAX_CPUS_PER_TASK).contains(&cpus_per_task) {
        bail!("--cpus-per-task {cpus_per_task}: expected between 1 and {MAX_CPUS_PER_TASK}");
    }
    for option in sbatch {
        if !option.starts_with("--") || option.len() > MAX_OPTION_LEN || option.chars().any(char::is_control) {
            bail!(
                "--sbatch {option:?}: expected one long sbatch option such as --partition=short, on one line, at most \
                 {MAX_OPTION_LEN} characters"
            );
        }
    }
    Ok(())
}

/// The `#SBATCH` lines of the `--sbatch` options.
pub(crate) fn extra_lines(sbatch: &[String]) -> String {
    sbatch.iter().map(|o| format!("#SBATCH {o}\n")).collect()
}

/// The folder, made absolute and checked (it and its `slurm/` folder for the jobs' output are made
/// with the scripts, by [`write_and_submit`]), refused if its path would not survive an `#SBATCH`
/// line (Slurm reads `%` as a file-name pattern and splits at blanks), if it cannot be a folder, or
/// if `holds_results` says it already has results.
pub(crate) fn job_folder(out: &Path, holds_results: impl Fn(&Path) -> bool) -> Result<PathBuf> {
    let dir = std::path::absolute(out).with_context(|| format!("cannot find {}", out.display()))?;
    let text = dir.to_string_lossy();
    if text.chars().any(|c| c.is_whitespace() || c.is_control() || "%'\"\\".contains(c)) {
        bail!("--out {}: a Slurm job's folder may not hold blanks, quotes, backslashes or `%`", dir.display());
    }
    if holds_results(&dir) {
        bail!("{} already holds results: give another --out", dir.display());
    }
    Outputs::check_folder(&dir.join("slurm"))?;
    Ok(dir)
}

/// What a job array runs: its name, its task count, each task's cores and output file's stem,
/// the `--sbatch` lines, and the command task I runs with `--shard I/N --out <shards>I --quiet`
/// added.
pub(crate) struct ArrayJob<'a> {
    pub(crate) name: &'a str,
    pub(crate) tasks: usize,
    pub(crate) cpus: usize,
    pub(crate) dir: &'a Path,
    pub(crate) output: &'a str,
    pub(crate) extra: &'a str,
    pub(crate) command: &'a str,
}

impl ArrayJob<'_> {
    /// The array script's lines after its header comment: the `#SBATCH` lines, and each task's
    /// command into `DIR/shards/I`, one rayon thread per core Slurm gave it.
    pub(crate) fn body(&self) -> String {
        let ArrayJob { name, tasks, cpus, dir, output, extra, command } = self;
        format!(
            "#SBATCH --job-name={name}\n\
             #SBATCH --array=1-{tasks}\n\
             #SBATCH --cpus-per-task={cpus}\n\
             #SBATCH --output={shown}/slurm/{output}-%a.out\n\
             {extra}\
             set -euo pipefail\n\
             export RAYON_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-1}}\"\n\
             exec {command} --shard \"${{SLURM_ARRAY_TASK_ID}}/{tasks}\" --out {shards}\"${{SLURM_ARRAY_TASK_ID}}\" --quiet\n",
            shown = dir.display(),
            shards = quoted(&format!("{}/shards/", dir.to_string_lossy())),
        )
    }
}

/// This program's own path, quoted, for a job to run.
pub(crate) fn this_binary() -> Result<String> {
    let binary = std::env::current_exe().context("cannot find this program's own path for the job")?;
    Ok(quoted(&binary.to_string_lossy()))
}

/// Refuses to replace another job's script at `path` (`what` names the job in the error).
fn check_script(path: &Path, text: &str, what: &str) -> Result<()> {
    if let Ok(old) = std::fs::read_to_string(path)
        && old != text
    {
        bail!("{} holds another {what}'s script: give another --out", path.display());
    }
    Ok(())
}

/// Writes a script.
fn write_script(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// Submits a script with `sbatch --parsable`, after `dependency` has ended if given; returns the
/// job's id.
pub(crate) fn submit(script: &Path, dependency: Option<&str>) -> Result<String> {
    let mut sbatch = std::process::Command::new("sbatch");
    sbatch.arg("--parsable");
    if let Some(job) = dependency {
        sbatch.arg(format!("--dependency=afterany:{job}"));
    }
    let output = sbatch
        .arg(script)
        .output()
        .map_err(|e| anyhow!("cannot run sbatch ({e}): --submit needs Slurm's sbatch on PATH, as on a login node"))?;
    if !output.status.success() {
        bail!("sbatch refused {}: {}", script.display(), String::from_utf8_lossy(&output.stderr).trim());
    }
    let said = String::from_utf8_lossy(&output.stdout);
    let job = said.trim().split(';').next().unwrap_or_default().to_owned();
    if job.is_empty() || !job.chars().all(|c| c.is_ascii_digit()) {
        bail!("sbatch answered `{}`, not a job id", said.trim());
    }
    Ok(job)
}

/// A job ready to write: its folder, its array and merge scripts (file name, text), what it is
/// (`sweep`, `calibration`), what the array holds (`5 points in 4 shards`) and where its results
/// will be.
pub(crate) struct Job<'a> {
    pub dir: &'a Path,
    pub array: (&'a str, String),
    pub merge: (&'a str, String),
    pub what: &'a str,
    pub holds: String,
    pub results: PathBuf,
}

/// Writes the job's scripts (refusing another job's) and, with `submit`, submits both, the merge
/// after every array task has ended; returns what to tell the user.
pub(crate) fn write_and_submit(job: &Job<'_>, submit_now: bool) -> Result<String> {
    let (array_path, merge_path) = (job.dir.join(job.array.0), job.dir.join(job.merge.0));
    let by_hand = format!(
        "job=$(sbatch --parsable {}); sbatch --dependency=afterany:$job {}",
        array_path.display(),
        merge_path.display()
    );
    if submit_now && array_path.exists() {
        // Its jobs may be queued or running: a second array would write the same folders.
        bail!(
            "{} already holds this {}'s job scripts, perhaps submitted: check `squeue`, then submit them by hand \
             ({by_hand}) or give another --out",
            job.dir.display(),
            job.what
        );
    }
    check_script(&array_path, &job.array.1, job.what)?;
    check_script(&merge_path, &job.merge.1, job.what)?;
    // Both scripts and the jobs' output folder are made before either is written; until `keep`, a
    // refusal removes what was made.
    let mut outputs = Outputs::new();
    outputs.folder(&job.dir.join("slurm"))?;
    outputs.file(&array_path)?;
    outputs.file(&merge_path)?;
    write_script(&array_path, &job.array.1)?;
    write_script(&merge_path, &job.merge.1)?;
    outputs.keep();
    if !submit_now {
        return Ok(format!(
            "wrote {} ({}) and {}; submit them with\n  job=$(sbatch --parsable {})\n  \
             sbatch --dependency=afterany:$job {}",
            array_path.display(),
            job.holds,
            merge_path.display(),
            array_path.display(),
            merge_path.display()
        ));
    }
    let written = |e: anyhow::Error| {
        e.context(format!("the scripts are written in {}: submit them where Slurm runs", job.dir.display()))
    };
    let array_job = submit(&array_path, None).map_err(written)?;
    let merge_job = submit(&merge_path, Some(&array_job)).map_err(written)?;
    Ok(format!(
        "submitted job array {array_job} ({}) and merge job {merge_job}; when they end, the results are in {} \
         (squeue -j {array_job},{merge_job} shows them)",
        job.holds,
        job.results.display()
    ))
}
