//! Paper 002's labriform rower (scenes/p002_labriform_rower.ron): the bad input of fins and rowing
//! strokes (its cases B3 and C3 run through the validation library: tests/engine/validation.rs).

use crate::support::scene_text;

fn rower_text() -> String {
    std::fs::read_to_string(crate::support::root().join("scenes/p002_labriform_rower.ron")).expect("shipped")
}

#[test]
fn a_stroke_ratio_that_is_not_positive_is_located() {
    let text = rower_text().replace("ratio: 3.0", "ratio: 0.0");
    let error = scene_text("rower.ron", &text).map(|_| ()).expect_err("rejected").to_string();
    let line = text.lines().position(|l| l.contains("ratio: 0.0")).expect("in the text") + 1;
    assert!(error.starts_with(&format!("rower.ron:{line}:")), "{error}");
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
