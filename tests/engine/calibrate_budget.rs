//! Budgets and fits: `nekton calibrate --budget N` runs the scene exactly N times, the
//! first at its written values (the start), with every optimiser, and reports the least error of
//! those runs, so never a fit worse than the start; a budget below 1, above the most, or not a
//! count is refused. Through the binary, on `scenes/capsule_drop.ron` as `calibration.rs` fits it.

use crate::bad_input::nekton;
use crate::support::root;
use std::path::{Path, PathBuf};

const SCENE: &str = "scenes/capsule_drop.ron";
/// The three fitted values and their bounds.
const FITS: [&str; 3] = [
    "robots[drop].params.links[0].drag[0].cd[2]=0.5:2.0",
    "robots[drop].params.links[0].added_mass.translational[2]=0.05:0.4",
    "robots[drop].params.links[0].buoyancy_offset[2]=0.001:0.01",
];
/// Their values in the scene as shipped, the target's truth.
const TRUTH: [f64; 3] = [1.0, 0.18, 0.004];
/// Their values in the perturbed copy (35-45 % off).
const PERTURBED: [f64; 3] = [1.4, 0.117, 0.0058];

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-budget-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// The target (`nekton run --csv` of the scene as shipped) and a copy of the scene with the
/// three values at [`PERTURBED`].
fn setup(dir: &Path) -> (PathBuf, PathBuf) {
    let run = dir.join("target");
    let (code, _, err) =
        nekton(&["run", &root().join(SCENE).to_string_lossy(), "--csv", &run.to_string_lossy(), "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    (run.join("drop.csv"), crate::calibration::perturbed(dir))
}

/// `nekton calibrate SCENE --target TARGET --fit ... --out OUT --quiet EXTRA...`.
fn calibrate(scene: &Path, target: &Path, out: &Path, extra: &[&str]) -> (Option<i32>, String, String) {
    let mut args = vec!["calibrate", scene.to_str().expect("utf-8"), "--target", target.to_str().expect("utf-8")];
    for fit in FITS {
        args.extend(["--fit", fit]);
    }
    args.extend(["--out", out.to_str().expect("utf-8"), "--quiet"]);
    args.extend(extra);
    nekton(&args)
}

/// The journal's rows (after its key and header), in the order written: the values and the error.
fn journal(out: &Path) -> Vec<(Vec<f64>, f64)> {
    let text = std::fs::read_to_string(out.join("evaluations.csv")).expect("the journal");
    text.lines()
        .skip(2)
        .map(|line| {
            let cells: Vec<f64> = line.split(',').take(4).map(|c| c.parse().expect("a number")).collect();
            (cells[..3].to_vec(), cells[3])
        })
        .collect()
}

/// `result.csv`: the evaluations, the error and the fitted values.
fn result(out: &Path) -> (usize, f64, Vec<f64>) {
    let text = std::fs::read_to_string(out.join("result.csv")).expect("result.csv");
    // seed, evaluations, seconds, error, then the values.
    let row: Vec<&str> = text.lines().nth(1).expect("a row").split(',').collect();
    let values = row[4..].iter().map(|c| c.parse().expect("a value")).collect();
    (row[1].parse().expect("a count"), row[3].parse().expect("an error"), values)
}

#[test]
fn budget_one_runs_the_start_alone_and_reports_its_error() {
    let dir = temp("one");
    let (target, scene) = setup(&dir);
    let optimisers: [&[&str]; 4] = [
        &["--optimiser", "cmaes"],
        &["--optimiser", "nelder-mead"],
        &["--optimiser", "ga"],
        &["--optimiser", "ga", "--pareto", "--weights", "position=1,pitch=0.01"],
    ];
    for (k, optimiser) in optimisers.into_iter().enumerate() {
        let out = dir.join(format!("fit{k}"));
        let (code, stdout, err) = calibrate(&scene, &target, &out, &[&["--budget", "1"][..], optimiser].concat());
        assert_eq!(code, Some(0), "{optimiser:?}: {err}");
        let rows = journal(&out);
        assert_eq!(rows.len(), 1, "{optimiser:?}: one evaluation");
        assert_eq!(rows[0].0, PERTURBED, "{optimiser:?}: the evaluation is the start");
        let (evaluations, error, values) = result(&out);
        assert_eq!((evaluations, values.as_slice()), (1, &PERTURBED[..]), "{optimiser:?}: the fit is the start");
        assert_eq!(error, rows[0].1, "{optimiser:?}: the reported error is the start's");
        assert!(stdout.contains("fitted in 1 evaluations"), "{optimiser:?}: {stdout}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn budget_n_runs_exactly_n_evaluations_and_reports_the_least_of_them() {
    // Three values: a CMA-ES generation is 4 + floor(3 ln 3) = 7 points, so 10 is the start, one
    // generation and the next cut to 2; Nelder-Mead asks one point at a time; the GA's 90 is the
    // start, 79 random members and the first 10 children of the first generation.
    let dir = temp("count");
    let (target, scene) = setup(&dir);
    for (optimiser, budget) in [("cmaes", 10), ("nelder-mead", 10), ("ga", 90)] {
        let out = dir.join(optimiser);
        let budget_text = budget.to_string();
        let (code, stdout, err) =
            calibrate(&scene, &target, &out, &["--optimiser", optimiser, "--budget", budget_text.as_str()]);
        assert_eq!(code, Some(0), "{optimiser}: {err}");
        let rows = journal(&out);
        assert_eq!(rows.len(), budget, "{optimiser}: one journal row per evaluation");
        assert_eq!(rows[0].0, PERTURBED, "{optimiser}: the start first");
        let (evaluations, error, values) = result(&out);
        assert_eq!(evaluations, budget, "{optimiser}");
        assert!(stdout.contains(&format!("fitted in {budget} evaluations")), "{optimiser}: {stdout}");
        let least = rows.iter().map(|(_, e)| *e).fold(f64::INFINITY, f64::min);
        assert_eq!(error, least, "{optimiser}: the reported error is the least evaluated");
        assert!(error <= rows[0].1, "{optimiser}: {error} is above the start's {}", rows[0].1);
        assert!(rows.iter().any(|(x, e)| *x == values && *e == error), "{optimiser}: the fit is a point evaluated");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn from_the_truth_no_budget_moves_the_fit_off_the_start() {
    // The scene as shipped is the target's own: every point a small budget reaches is further
    // off, so the fit must stay at the start, not report the best of what the minimiser tried.
    let dir = temp("truth");
    let (target, _) = setup(&dir);
    let scene = root().join(SCENE);
    for (optimiser, budget) in [("cmaes", "9"), ("nelder-mead", "5"), ("ga", "81")] {
        let out = dir.join(optimiser);
        let (code, _, err) = calibrate(&scene, &target, &out, &["--optimiser", optimiser, "--budget", budget]);
        assert_eq!(code, Some(0), "{optimiser}: {err}");
        let rows = journal(&out);
        assert_eq!(rows[0].0, TRUTH, "{optimiser}: the start first");
        // (At least: the GA may breed a copy of the start.)
        assert!(rows[1..].iter().all(|(_, e)| *e >= rows[0].1), "{optimiser}: a point nearer than the truth?");
        let (_, error, values) = result(&out);
        assert_eq!((values.as_slice(), error), (&TRUTH[..], rows[0].1), "{optimiser}: the fit is the start");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_budget_below_one_above_the_most_or_not_a_count_is_refused_naming_the_flag() {
    let dir = temp("refused");
    let (target, scene) = setup(&dir);
    let cases = [
        ("0", "--budget 0: expected 1 to 1000000 evaluations"),
        ("1000001", "--budget 1000001: expected 1 to 1000000 evaluations"),
        ("18446744073709551616", "--budget"),
        ("-1", "--budget"),
        ("inf", "--budget"),
        ("NaN", "--budget"),
        ("1e3", "--budget"),
        ("2.5", "--budget"),
    ];
    for (budget, said) in cases {
        for optimiser in ["cmaes", "ga"] {
            let out = dir.join(format!("out-{optimiser}"));
            let flag = format!("--budget={budget}");
            let (code, _, err) = calibrate(&scene, &target, &out, &["--optimiser", optimiser, flag.as_str()]);
            assert_eq!(code, Some(2), "{optimiser} {flag}: {err}");
            assert!(err.contains(said), "{optimiser} {flag}: expected `{said}` in\n{err}");
            assert!(!out.join("evaluations.csv").exists(), "{optimiser} {flag}: nothing ran");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_cut_run_resumed_with_a_larger_budget_ends_as_one_run_with_it() {
    // The cut generation's points are the first of that generation in the larger run, so they
    // replay from the journal: CMA-ES 10 then 20 (start, 7, 7, 5: 10 replayed), the GA 40 (its
    // first population cut) then 100 (start, 79, 20 children: 40 replayed).
    let dir = temp("resume");
    let (target, scene) = setup(&dir);
    for (optimiser, first, then) in [("cmaes", "10", 20), ("ga", "40", 100)] {
        let (resumed, whole) = (dir.join(format!("{optimiser}-resumed")), dir.join(format!("{optimiser}-whole")));
        let then_text = then.to_string();
        let run =
            |out: &Path, budget: &str| calibrate(&scene, &target, out, &["--optimiser", optimiser, "--budget", budget]);
        let (code, _, err) = run(&resumed, first);
        assert_eq!(code, Some(0), "{optimiser}: {err}");
        let (code, _, err) = run(&resumed, then_text.as_str());
        assert_eq!(code, Some(0), "{optimiser}: {err}");
        assert!(err.contains(&format!("resuming: {first} evaluations replayed")), "{optimiser}: {err}");
        let (code, _, err) = run(&whole, then_text.as_str());
        assert_eq!(code, Some(0), "{optimiser}: {err}");
        // Every evaluation of a fresh run is a row; a resumed one adds none for a point it
        // replays (the GA may breed a copy of a replayed member).
        assert_eq!(journal(&whole).len(), then, "{optimiser}");
        assert!(journal(&resumed).len() <= then, "{optimiser}: no point replayed runs again");
        let ((n_a, e_a, x_a), (n_b, e_b, x_b)) = (result(&resumed), result(&whole));
        assert_eq!(n_a, n_b, "{optimiser}");
        assert_eq!(e_a.to_bits(), e_b.to_bits(), "{optimiser}");
        assert_eq!(
            x_a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            x_b.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "{optimiser}"
        );
        let fitted = |dir: &Path| std::fs::read_to_string(dir.join("fitted.ron")).expect("fitted.ron");
        assert_eq!(fitted(&resumed), fitted(&whole), "{optimiser}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
