//! Paper 002's labriform rower (scenes/p002_labriform_rower.ron): its speed at every stroke ratio
//! beside the paper's, its motor's speed limit, and the bad input of fins, strokes and cups (its
//! cases B3 and C3 run through the validation library: tests/engine/validation.rs).

use crate::support::{root, scene_text};
use nekton::scene::{Assignment, load_scene_with};

/// The motor's no-load speed, rad/s, as the scene gives it: paper 002's 0.11 s per 60 deg.
const NO_LOAD_SPEED: f64 = 9.52;

/// The paper's peak forward speeds (its Figs. 22-29, read in its text), m/s, by R_F; at R_F = 5
/// the power stroke's (the recovery's is 0.028); none at R_F = 1 ("no noticeable velocity gain").
const PAPER_PEAKS: [(f64, Option<f64>); 5] =
    [(1.0, None), (2.0, Some(0.038)), (3.0, Some(0.054)), (4.0, Some(0.042)), (5.0, Some(0.058))];

/// The shipped rower with one value set by path, run through its whole duration; `each_step` sees
/// the engine after every step.
fn run_rower(path: &str, value: &str, mut each_step: impl FnMut(&nekton::core::Engine)) -> nekton::core::Engine {
    let file = root().join("scenes/p002_labriform_rower.ron");
    let sets = [Assignment { path: path.to_owned(), value: value.to_owned() }];
    let scene = load_scene_with(&file.to_string_lossy(), &nekton::registry(), &sets).expect("the scene reads");
    let mut engine = scene.build_engine().expect("builds");
    while engine.time() < scene.duration - 1e-9 {
        engine.step().unwrap_or_else(|e| panic!("{path} = {value}: {e}"));
        each_step(&engine);
    }
    engine
}

#[test]
fn the_rower_at_every_stroke_ratio_beside_the_paper_and_no_fin_faster_than_its_motor() {
    println!("R_F   U m/s   peak m/s   paper's peak m/s   fastest fin rad/s");
    for (ratio, paper) in PAPER_PEAKS {
        let mut fastest: f64 = 0.0;
        let engine = run_rower("robots[rower].gait.ratio", &format!("{ratio:?}"), |e| {
            for joint in ["shoulder_left", "shoulder_right"] {
                fastest = fastest.max(e.joint_state("rower", joint).expect("a shoulder").rate.abs());
            }
        });
        let summary = &engine.summaries()[0];
        let cycles = &engine.cycles()[0].1;
        let peak = cycles.iter().map(|c| c.max_speed).fold(0.0, f64::max);
        let paper = paper.map_or("-".to_owned(), |p| format!("{p:.3}"));
        println!("{ratio:.0}     {:.4}  {peak:.4}     {paper:>6}             {fastest:.3}", summary.forward_speed);
        // The motor's line gives no torque at the no-load speed: only the water and the body's own
        // turning could carry a fin past it, by no more than 1 %.
        assert!(fastest <= 1.01 * NO_LOAD_SPEED, "R_F = {ratio}: a fin turned at {fastest} rad/s");
        assert!(cycles.len() >= 5, "R_F = {ratio}: {} whole cycles after settling", cycles.len());
    }
}

/// The rower's cycle-mean speed with its fins' cup set to `cupped` (RON text).
fn speed_with_cup(cupped: &str) -> f64 {
    run_rower("robots[rower].params.fin.cupped", cupped, |_| {}).summaries()[0].forward_speed
}

#[test]
fn the_cup_leads_with_its_concave_face_in_the_power_stroke() {
    // The concave face drags more: the rower swims forward with a deep cup (Hoerner's hollow
    // hemisphere, whose factors outweigh the stroke's ratio), and backward with its two factors
    // swapped (the convex face then leads in the power stroke).
    let forward = speed_with_cup("(power: 1.214, recovery: 0.325)");
    let swapped = speed_with_cup("(power: 0.325, recovery: 1.214)");
    println!("U with the cup {forward:.4} m/s, with its faces swapped {swapped:.4} m/s");
    assert!(forward > 0.0 && swapped < 0.0, "cup {forward}, swapped {swapped}");
}

/// The error of the shipped rower with `from` replaced by `to`, checked to start at the line that
/// holds `at`.
fn located_error(from: &str, to: &str, at: &str) -> String {
    let text = std::fs::read_to_string(root().join("scenes/p002_labriform_rower.ron")).expect("shipped");
    let text = text.replace(from, to);
    let error = scene_text("rower.ron", &text).map(|_| ()).expect_err("rejected").to_string();
    let line = text.lines().position(|l| l.contains(at)).expect("in the text") + 1;
    assert!(error.starts_with(&format!("rower.ron:{line}:")), "{error}");
    error
}

#[test]
fn a_cup_factor_that_is_negative_is_located() {
    // Located at the plugin parameter's top field, `fin`, with the whole path in the message.
    let error = located_error("cupped: (power: 1.032", "cupped: (power: -1.032", "fin: (span");
    assert!(error.contains("robots[rower].params.fin.cupped.power"), "{error}");
}

#[test]
fn a_stroke_ratio_that_is_not_positive_is_located() {
    let error = located_error("ratio: 3.0", "ratio: 0.0", "ratio: 0.0");
    assert!(error.contains("robots[rower].gait.ratio") && error.contains("R_F > 0"), "{error}");
}

#[test]
fn a_fin_with_zero_area_is_located() {
    let text = r#"(
    version: 1,
    duration: 1.0,
    robots: [
        (
            name: "finned",
            morphology: "chain",
            params: (links: [
                (name: "plate", shape: Box(half_extents: (0.001, 0.025, 0.01)), mass: 0.003,
                 fin: (planform: Rectangle(span: 0.05, chord: 0.0), span_axis: (0.0, 1.0, 0.0), normal: (1.0, 0.0, 0.0), law: Labriform)),
            ]),
        ),
    ],
)"#;
    let error = scene_text("fin.ron", text).map(|_| ()).expect_err("rejected").to_string();
    assert!(error.starts_with("fin.ron:10:18: robots[finned].params.links[0].fin:"), "{error}");
    assert!(error.contains("positive"), "{error}");
}
