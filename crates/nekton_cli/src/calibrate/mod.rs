//! `nekton calibrate`: fits a scene's unknown values to a measured trajectory of one of its robots
//! (`docs/calibration.md`). Everything is read and checked before the first run (bad input exits
//! 2, located); then the scene runs at its written values (the first evaluation of the budget)
//! and the minimiser runs it at each point it asks for, on all cores, never more often than
//! `--budget` in all, each point's error appended to the journal; the fitted scene (the least
//! error of all evaluations, so never worse than the start), the report and the figure come last.

mod args;
mod figure;
mod merge;
mod report;
mod slurm;

pub use args::{AlignArg, CalibrateAction, CalibrateArgs, CalibrateCommand, ObjectiveArg, OptimiserArg};

use crate::CliError;
use anyhow::{Context, Result, anyhow, bail};
use indicatif::{ProgressBar, ProgressStyle};
use nekton_calibrate::{Bounds, GaSettings, Least, Member, Method, Settings, minimise, pareto_front};
use nekton_run::calibration::{Alignment, Calibration, CycleTarget, Goal, Measure, Objective, Target, Term};
use nekton_run::calibration::{FAILED, JOURNAL, Journal};
use nekton_scene::{Registry, SceneSource, written_value};
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::Instant;

/// Most evaluations of one calibration.
const MAX_BUDGET: usize = 1_000_000;
/// Largest start offset `--align time` may try, s.
const MAX_OFFSET: f64 = 1e4;
/// The genetic algorithm's population (paper 004's).
const GA_POPULATION: usize = 80;

/// One fitted value: its path, its bounds and where the fit starts.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Fitted {
    /// The path, as `--set` takes it.
    pub path: String,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// The scene's written value (the bounds' middle if the scene leaves it at its default).
    pub start: f64,
}

/// A calibration read and checked, ready to run.
pub(crate) struct Prepared<'a> {
    /// The fitted values.
    pub fitted: Vec<Fitted>,
    /// The problem the objective runs.
    pub problem: Calibration<'a>,
    /// The target's text (for the journal's key).
    target_text: String,
    /// Most evaluations.
    pub budget: usize,
}

/// `PATH=LO:HI`, its bounds finite and `LO < HI`.
fn parse_fit(text: &str) -> Result<(String, f64, f64)> {
    let bad = |why: &str| anyhow!("--fit {text}: {why}");
    let (path, bounds) = text.rsplit_once('=').ok_or_else(|| bad("expected PATH=LO:HI"))?;
    let (lo, hi) = bounds.split_once(':').ok_or_else(|| bad("expected bounds LO:HI"))?;
    let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(lo), Some(hi)) = (number(lo), number(hi)) else {
        return Err(bad("expected bounds LO:HI of finite numbers"));
    };
    if lo >= hi {
        return Err(bad(&format!("expected LO below HI, got {lo} and {hi}")));
    }
    Ok((path.trim().to_owned(), lo, hi))
}

/// `--weights`: each `NAME=WEIGHT`, its name known to `known` (which says why not), the weight
/// above 0 and at most 1e9, no name twice.
fn weights<T: PartialEq + std::fmt::Display>(
    weights: &[String],
    known: impl Fn(&str) -> Result<T, String>,
) -> Result<Vec<(T, f64)>> {
    let mut terms: Vec<(T, f64)> = Vec::new();
    for w in weights {
        let (name, value) = w.split_once('=').ok_or_else(|| anyhow!("--weights {w}: expected TERM=WEIGHT"))?;
        let term = known(name.trim()).map_err(|why| anyhow!("--weights {w}: {why}"))?;
        let weight = value.trim().parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0 && *v <= 1e9);
        let weight = weight.ok_or_else(|| anyhow!("--weights {w}: expected a weight above 0 and at most 1e9"))?;
        if terms.iter().any(|(t, _)| *t == term) {
            bail!("--weights {w}: `{term}` is weighted twice");
        }
        terms.push((term, weight));
    }
    Ok(terms)
}

/// The objective's terms from `--weights` (default: position 1 and each angle 0.01).
fn terms(given: &[String], target: &Target) -> Result<Vec<(Term, f64)>> {
    if given.is_empty() {
        let mut terms = Vec::new();
        if target.columns.iter().any(|(c, _)| c.is_position()) {
            terms.push((Term::Position, 1.0));
        }
        terms.extend(target.columns.iter().filter(|(c, _)| !c.is_position()).map(|(c, _)| (Term::Column(*c), 0.01)));
        return Ok(terms);
    }
    weights(given, |name| {
        Term::from_name(name)
            .ok_or_else(|| format!("no term `{name}`; the terms are position, x, y, z, roll, pitch, yaw"))
    })
}

/// `--window` and `--max-offset`, for every objective (their values enter the journal's key and
/// a Slurm job's command): each within its range, and given only where it has an effect, the band
/// of `--objective dtw` and the offset of `--align time` or `both`. Given elsewhere, each is
/// refused rather than warned of, as `--align` is with a table of cycles: a flag that changes
/// nothing is a mistake in the command (another objective or alignment meant), and calibrate has
/// no --deny-warnings to make a warning count.
fn window_and_offset(args: &CalibrateArgs) -> Result<()> {
    let objective = match args.objective {
        ObjectiveArg::Rmse => "rmse",
        ObjectiveArg::Dtw => "dtw",
        ObjectiveArg::Cycles => "cycles",
    };
    if let Some(window) = args.window {
        if !(window > 0.0 && window <= 1.0) {
            bail!("--window {window}: expected a fraction of the rows in (0, 1]");
        }
        if args.objective != ObjectiveArg::Dtw {
            bail!("--window {window} has no effect with --objective {objective}: it is the band of --objective dtw");
        }
    }
    if let Some(offset) = args.max_offset {
        if !(offset.is_finite() && (0.0..=MAX_OFFSET).contains(&offset)) {
            bail!("--max-offset {offset}: expected a time from 0 to {MAX_OFFSET} s");
        }
        if !matches!(args.align, AlignArg::Time | AlignArg::Both) {
            bail!(
                "--max-offset {offset} has no effect without --align time or both (it bounds the start offset they \
                 fit)"
            );
        }
    }
    Ok(())
}

/// The objective the arguments ask for, checked against the target.
fn objective(args: &CalibrateArgs, target: &Target) -> Result<Objective> {
    window_and_offset(args)?;
    let measure = match args.objective {
        ObjectiveArg::Rmse | ObjectiveArg::Cycles => Measure::Rmse,
        ObjectiveArg::Dtw => Measure::Dtw { window: args.window() },
    };
    let alignment = Alignment {
        time: matches!(args.align, AlignArg::Time | AlignArg::Both).then_some(args.max_offset()),
        frame: matches!(args.align, AlignArg::Frame | AlignArg::Both),
    };
    let objective = Objective { measure, terms: terms(&args.weights, target)?, alignment };
    objective.check(target)?;
    Ok(objective)
}

/// The per-cycle terms from `--weights` (default: every metric the table gives, weight 1).
fn cycle_terms(args: &CalibrateArgs, table: &CycleTarget) -> Result<Vec<(String, f64)>> {
    if args.align != AlignArg::None {
        bail!("--align aligns a trajectory; a table of cycles has nothing to align");
    }
    window_and_offset(args)?;
    if args.weights.is_empty() {
        return Ok(table.metrics.iter().map(|(m, _)| ((*m).to_owned(), 1.0)).collect());
    }
    weights(&args.weights, |name| {
        if table.metric(name).is_some() {
            return Ok(name.to_owned());
        }
        let has: Vec<&str> = table.metrics.iter().map(|(m, _)| *m).collect();
        Err(format!("the table {} gives no `{name}`; it gives {}", table.path, has.join(", ")))
    })
}

/// The fitted values: each path addresses a number in the scene (or a field left at its
/// default), within its bounds, and the scene loads at each bound.
fn fitted_values(args: &CalibrateArgs, source: &SceneSource, registry: &Registry) -> Result<Vec<Fitted>> {
    let mut fitted: Vec<Fitted> = Vec::new();
    for text in &args.fit {
        let (path, lo, hi) = parse_fit(text)?;
        if fitted.iter().any(|f| f.path == path) {
            bail!("--fit {text}: `{path}` is fitted twice");
        }
        let written = written_value(source, &path).with_context(|| format!("--fit {text}"))?;
        let start = match written {
            None => 0.5 * (lo + hi),
            Some(value) => value.parse::<f64>().map_err(|_| {
                anyhow!("--fit {text}: the scene's value at `{path}` is `{value}`, not a number to fit")
            })?,
        };
        if !(lo..=hi).contains(&start) {
            bail!("--fit {text}: the scene's value {start} is outside the bounds {lo} to {hi}; start inside them");
        }
        fitted.push(Fitted { path, lo, hi, start });
    }
    let starts: Vec<f64> = fitted.iter().map(|f| f.start).collect();
    let paths: Vec<String> = fitted.iter().map(|f| f.path.clone()).collect();
    for (k, f) in fitted.iter().enumerate() {
        for bound in [f.lo, f.hi] {
            let mut x = starts.clone();
            x[k] = bound;
            nekton_scene::load_source_with(source, registry, &nekton_run::calibration::assignments(&paths, &x))
                .map_err(|e| anyhow!("--fit {}={}:{}: at {bound} the scene does not read: {e}", f.path, f.lo, f.hi))?;
        }
    }
    Ok(fitted)
}

/// Reads and checks everything before the first run.
fn prepare<'a>(args: &CalibrateArgs, registry: &'a Registry) -> Result<Prepared<'a>> {
    let path = args.scene().to_string_lossy().into_owned();
    let text = std::fs::read_to_string(args.scene()).with_context(|| format!("cannot read scene `{path}`"))?;
    let source = SceneSource::new(path, text);
    let fitted = fitted_values(args, &source, registry)?;
    let starts: Vec<f64> = fitted.iter().map(|f| f.start).collect();
    let paths: Vec<String> = fitted.iter().map(|f| f.path.clone()).collect();
    let scene =
        nekton_scene::load_source_with(&source, registry, &nekton_run::calibration::assignments(&paths, &starts))?;
    let names: Vec<&str> = scene.robots.iter().map(|r| r.name.as_str()).collect();
    let robot = match (&args.robot, names.as_slice()) {
        (Some(name), _) if names.contains(&name.as_str()) => name.clone(),
        (Some(name), _) => bail!("--robot {name}: the scene has no such robot; its robots are {}", names.join(", ")),
        (None, [only]) => (*only).to_owned(),
        (None, _) => {
            bail!("the scene has {} robots ({}): name the target's with --robot", names.len(), names.join(", "))
        }
    };
    let target_path = args.target().to_string_lossy().into_owned();
    let target_text =
        std::fs::read_to_string(args.target()).with_context(|| format!("cannot read the target `{target_path}`"))?;
    let goal = if args.objective == ObjectiveArg::Cycles {
        let target = CycleTarget::parse(&target_path, &target_text)?;
        let terms = cycle_terms(args, &target)?;
        Goal::Cycles { target, terms }
    } else {
        let target = Target::parse(&target_path, &target_text)?;
        let objective = objective(args, &target)?;
        let (first, last) = (target.times[0], target.times[target.times.len() - 1]);
        let most = objective.alignment.time.unwrap_or(0.0);
        if first + most < 0.0 || last - most > scene.duration {
            bail!(
                "the target's times {first} to {last} s{} do not fall within the run's 0 to {} s",
                if most > 0.0 { format!(" (moved by up to {most} s)") } else { String::new() },
                scene.duration
            );
        }
        Goal::Trajectory { target, objective }
    };
    let budget = args.budget.unwrap_or(match args.optimiser {
        OptimiserArg::Ga => GA_POPULATION * 51,
        OptimiserArg::Cmaes | OptimiserArg::NelderMead => 1000,
    });
    // Any budget from one evaluation (the scene as written) is run exactly: the minimisers cut
    // the last generation to fit (`nekton_calibrate::minimise`).
    if !(1..=MAX_BUDGET).contains(&budget) {
        bail!(
            "--budget {budget}: expected 1 to {MAX_BUDGET} evaluations (the first runs the scene at its written \
             values)"
        );
    }
    if args.pareto {
        if args.optimiser != OptimiserArg::Ga {
            bail!("--pareto needs --optimiser ga (NSGA-II finds the front)");
        }
        let count = goal.terms().len();
        if count < 2 {
            bail!("--pareto needs an objective of two or more terms (see --weights); this one has {count}");
        }
    }
    let problem = Calibration { source, registry, paths, robot, goal };
    if let Goal::Cycles { target, .. } = &problem.goal {
        // The run must have every cycle the table names: the start point shows it before the fit.
        let track = problem.track(&starts).map_err(|e| anyhow!("the scene at its written values does not run: {e}"))?;
        problem.goal.evaluate(&track).map_err(|e| anyhow!("the table {}: {e}", target.path))?;
    }
    Ok(Prepared { fitted, problem, target_text, budget })
}

/// What makes two calibrations' evaluations the same: the scene, the target, the fitted paths and
/// the objective.
fn journal_key(args: &CalibrateArgs, prepared: &Prepared<'_>) -> String {
    let mut what = prepared.problem.source.text.clone();
    what.push('\n');
    what.push_str(&prepared.target_text);
    for f in &prepared.fitted {
        what.push_str(&format!("\n{}", f.path));
    }
    what.push_str(&format!(
        "\n{:?} {:?} {:?} {} {} {:?}",
        args.objective,
        args.align,
        prepared.problem.goal.terms(),
        args.max_offset(),
        args.window(),
        args.robot
    ));
    format!("{:016x}", crate::sweep::fnv1a(what.as_bytes()))
}

/// The best point a minimiser found.
pub(crate) struct Outcome {
    /// Its values.
    pub x: Vec<f64>,
    /// Its error.
    pub error: f64,
    /// How many evaluations the fit made, the start's included (at most the budget).
    pub evaluations: usize,
    /// Wall time, s.
    pub seconds: f64,
    /// With `--pareto`, the first front: each member's values and its terms' errors.
    pub front: Vec<nekton_calibrate::Member>,
}

/// Runs the minimiser, every point through the journal.
fn fit(args: &CalibrateArgs, prepared: &Prepared<'_>, journal: &Journal) -> Result<Outcome> {
    let n = prepared.fitted.len();
    let bounds =
        Bounds::new(prepared.fitted.iter().map(|f| f.lo).collect(), prepared.fitted.iter().map(|f| f.hi).collect())?;
    let start: Vec<f64> = prepared.fitted.iter().map(|f| f.start).collect();
    let per_generation = match args.optimiser {
        OptimiserArg::Cmaes => 4 + (3.0 * (n as f64).ln()).floor() as usize,
        OptimiserArg::Ga => GA_POPULATION,
        OptimiserArg::NelderMead => 1,
    };
    let bar = if args.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(prepared.budget as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} evaluations, ETA {eta} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let progress = Mutex::new((0usize, f64::INFINITY));
    let write_error = Mutex::new(None);
    let terms = prepared.problem.goal.terms().len();
    // A point's weighted error and its terms' errors, from the journal or from a run.
    let evaluate = |x: &[f64]| -> (f64, Vec<f64>) {
        let (error, each) = journal.cached(x).unwrap_or_else(|| {
            let (error, each, failure) = match prepared.problem.evaluate(x) {
                Ok((evaluation, _)) if evaluation.total.is_finite() => (evaluation.total, evaluation.terms, None),
                Ok(_) => (FAILED, vec![FAILED; terms], Some("the objective is not finite".to_owned())),
                Err(why) => (FAILED, vec![FAILED; terms], Some(why)),
            };
            if let Err(e) = journal.record(x, (error, &each), failure.as_deref())
                && let Ok(mut slot) = write_error.lock()
            {
                slot.get_or_insert(e);
            }
            (error, each)
        });
        if let Ok(mut p) = progress.lock() {
            p.0 += 1;
            p.1 = p.1.min(error);
            bar.set_position(p.0 as u64);
            bar.set_message(format!("generation {}, best {:.4e}", p.0.div_ceil(per_generation), p.1));
        }
        (error, each)
    };
    let objective = |x: &[f64]| evaluate(x).0;
    let started = Instant::now();
    let mut front = Vec::new();
    let (x, error, evaluations) = match args.optimiser {
        OptimiserArg::Cmaes | OptimiserArg::NelderMead => {
            let method =
                if args.optimiser == OptimiserArg::Cmaes { Method::CmaEs { step: 0.3 } } else { Method::NelderMead };
            let settings = Settings { method, budget: prepared.budget, seed: args.restart_seed(), target: None };
            let fit = minimise(objective, &bounds, &start, &settings)?;
            (fit.x, fit.value, fit.evaluations)
        }
        OptimiserArg::Ga => {
            // As many generations as the budget pays for, the last one cut to fit it.
            let generations = prepared.budget.div_ceil(GA_POPULATION).saturating_sub(1);
            let settings = GaSettings {
                generations,
                seed: args.restart_seed(),
                budget: Some(prepared.budget),
                ..GaSettings::default()
            };
            let weights: Vec<f64> = prepared.problem.goal.terms().iter().map(|(_, w, _)| *w).collect();
            // The least weighted error of every evaluation, the start's included, with the point's
            // objectives: with one objective the front's least; with --pareto the one the fitted
            // scene takes, which no evaluated point dominates (one that did would weigh less).
            let least: Least<Vec<f64>> = Least::new();
            let scored = |x: &[f64]| -> Vec<f64> {
                let (error, each) = evaluate(x);
                let objectives = if args.pareto { each } else { vec![error] };
                let weighted = if objectives.iter().any(|e| *e >= FAILED) {
                    FAILED
                } else if args.pareto {
                    objectives.iter().zip(&weights).map(|(e, w)| e * w).sum()
                } else {
                    error
                };
                least.offer(weighted, x, || objectives.clone());
                objectives
            };
            let (mut members, evaluations) = pareto_front(scored, &bounds, Some(start.as_slice()), &settings)?;
            let (error, x, objectives) =
                least.into_inner().ok_or_else(|| anyhow!("the genetic algorithm found no point"))?;
            if args.pareto {
                // The selection may have dropped it from the last population; it belongs on the
                // front all the same (no point evaluated dominates it).
                if !members.iter().any(|m| m.x == x) {
                    members.push(Member { x: x.clone(), objectives });
                    members.sort_by(|p, q| p.objectives[0].total_cmp(&q.objectives[0]));
                }
                front = members;
            }
            (x, error, evaluations)
        }
    };
    bar.finish_and_clear();
    if let Ok(Some(e)) = write_error.into_inner() {
        return Err(e.into());
    }
    Ok(Outcome { x, error, evaluations, seconds: started.elapsed().as_secs_f64(), front })
}

/// What a calibration reads (its scene and target) and writes in its folder (its journal and the
/// files its end writes; with `--slurm` the job's scripts, and the list and copies its merge
/// writes), checked before anything is made.
fn check_files(args: &CalibrateArgs) -> Result<(), nekton_run::OutputError> {
    let names: Vec<&str> = match args.slurm {
        Some(_) => slurm::SCRIPTS.into_iter().chain([merge::RESTARTS]).chain(merge::WRITTEN).collect(),
        None => std::iter::once(JOURNAL).chain(merge::WRITTEN).collect(),
    };
    let files = names.into_iter().map(|name| args.out().join(name)).collect();
    nekton_run::Outputs::check_apart(&[nekton_run::Written { flag: "--out", files }], &[args.scene(), args.target()])
}

/// `nekton calibrate`: a calibration, its Slurm job (`--slurm`), or the merge of its restarts.
pub(crate) fn command(command: &CalibrateCommand, registry: &Registry) -> Result<(), CliError> {
    match (&command.action, command.calibrate.slurm) {
        (Some(CalibrateAction::Merge(args)), _) => merge::command(args),
        (None, Some(restarts)) => {
            // Everything is read and checked here first: a job that would fail fails now.
            prepare(&command.calibrate, registry)?;
            check_files(&command.calibrate).map_err(CliError::bad_input)?;
            out!("{}", slurm::slurm(&command.calibrate, restarts)?);
            Ok(())
        }
        (None, None) => calibrate(&command.calibrate, registry),
    }
}

/// A calibration (or one restart of one).
fn calibrate(args: &CalibrateArgs, registry: &Registry) -> Result<(), CliError> {
    let (journal, prepared) = prepare(args, registry).and_then(|p| {
        check_files(args)?;
        // The folder is made and every file the end of the fit writes is checked before the
        // journal, the first file written, is opened: a fit whose scene, report, figure or result
        // could not be written is refused before it runs, leaving nothing behind.
        let mut outputs = nekton_run::Outputs::new();
        outputs.folder(args.out())?;
        for name in merge::WRITTEN {
            nekton_run::Outputs::check_file(&args.out().join(name))?;
        }
        let key = journal_key(args, &p);
        let paths: Vec<String> = p.fitted.iter().map(|f| f.path.clone()).collect();
        let terms: Vec<String> = p.problem.goal.terms().into_iter().map(|(name, _, _)| name).collect();
        let journal = Journal::open(args.out(), &key, &paths, &terms)?;
        for line in &journal.incomplete {
            eprintln!("{}:{line}: an incomplete line, ignored", args.out().join(JOURNAL).display());
        }
        outputs.keep();
        Ok((journal, p))
    })?;
    if journal.replayed > 0 {
        eprintln!("resuming: {} evaluations replayed from {}", journal.replayed, args.out().join(JOURNAL).display());
    }
    let outcome = fit(args, &prepared, &journal).map_err(CliError::run_failed)?;
    out!("{}", report::write(args, &prepared, &journal, &outcome).map_err(CliError::run_failed)?);
    Ok(())
}
