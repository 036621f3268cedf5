//! docs/validation.md's cases through the library `nekton validate` runs (nekton::validate): each
//! test runs one case's shipped scenes and asserts every check it returns; printed checks (a fit's
//! own data, stand-in inputs, numbers the page says why the engine cannot meet) are printed with
//! their error. The expected values are the literals in
//! `crates/nekton_validate/src/cases/`, copied from docs/validation.md.

use crate::bad_input::nekton;
use nekton::validate::cases;

/// Runs the case with these ids and asserts that no check fails.
fn assert_case(ids: &str) {
    let case = cases().into_iter().find(|c| c.ids == ids).unwrap_or_else(|| panic!("a case {ids}"));
    let checks = case.run(&nekton::registry()).unwrap_or_else(|e| panic!("{ids}: {e}"));
    assert!(!checks.is_empty(), "{ids} checks something");
    for k in &checks {
        println!(
            "{} {}: expected {}, got {} ({} {}) {}",
            k.case,
            k.quantity,
            k.expected,
            k.simulated,
            k.error_text(),
            k.band_text(),
            k.verdict()
        );
    }
    let failed: Vec<_> = checks.iter().filter(|k| k.passed() == Some(false)).collect();
    assert!(failed.is_empty(), "{ids}: {failed:#?}");
}

#[test]
fn a1_released_spheres_start_with_the_added_mass_acceleration() {
    assert_case("A1");
}

#[test]
fn a2_falling_sphere_follows_the_tanh_law() {
    assert_case("A2");
}

#[test]
fn a3_pendulum_period_and_decay() {
    assert_case("A3");
}

#[test]
fn a4_lamb_factors_through_inspect() {
    assert_case("A4");
}

#[test]
fn a5_spheroid_matrix_by_lamb_and_by_the_integrals() {
    assert_case("A5");
}

#[test]
fn a6_labriform_body_on_the_papers_basis() {
    assert_case("A6");
}

#[test]
fn a7_cylinder_roll_period() {
    assert_case("A7");
}

#[test]
fn a8_light_plate_accelerates_with_its_added_mass_normal_and_without_it_in_plane() {
    assert_case("A8");
}

#[test]
fn a9_towed_body_thrust_power_and_efficiency_prescribed_and_on_a_towing_rig() {
    assert_case("A9");
}

#[test]
fn c1_b1_b2_steady_speed_against_tail_beat_frequency() {
    assert_case("C1, B1, B2");
}

#[test]
fn c2_rigid_body_fitting_errs_less_than_curve_fitting_for_one_to_four_links() {
    assert_case("C2");
}

#[test]
fn b3_c3_the_rower_needs_an_unequal_stroke_and_matches_the_experiment() {
    assert_case("C3, B3");
}

#[test]
fn b4_carangiform_is_the_cheaper_at_one_speed() {
    assert_case("B4");
}

#[test]
fn b5_the_switch_does_not_jump_and_lowers_the_cost_of_transport() {
    assert_case("B5");
}

#[test]
fn c4_c5_the_fitted_stroke_holds_its_third_cycle_surge_and_heave() {
    assert_case("C4, C5");
}

#[test]
fn c6_the_fitted_robot_holds_the_yaw_manoeuvre() {
    assert_case("C6");
}

#[test]
fn every_case_of_the_validation_page_is_in_the_library() {
    // docs/validation.md's cases A1-A9, B1-B5, C1-C6: each is run by the library, once.
    let mut ids: Vec<String> =
        cases().iter().flat_map(|c| c.each_id().map(str::to_owned).collect::<Vec<_>>()).collect();
    ids.sort();
    let all = [
        "A1", "A2", "A3", "A4", "A5", "A6", "A7", "A8", "A9", "B1", "B2", "B3", "B4", "B5", "C1", "C2", "C3", "C4",
        "C5", "C6",
    ];
    assert_eq!(ids, all);
    assert!(cases().iter().all(|c| !c.source.is_empty() && c.scenes.starts_with("scenes/")));
}

#[test]
fn the_shipped_report_is_what_validate_writes_and_bad_case_ids_are_refused() {
    // docs/validation_report.md is `nekton validate --out docs`'s output; a run that fails a check
    // exits 1 (the report's unit test), an unknown --cases id exits 2 naming the known ones.
    let dir = std::env::temp_dir().join(format!("nekton-validate-{}", std::process::id()));
    let (code, out, err) = nekton(&["validate", "--out", &dir.to_string_lossy()]);
    assert_eq!(code, Some(0), "{out} {err}");
    assert!(out.contains("0 fail") && out.contains("0 cases could not run"), "{out}");
    let written = std::fs::read_to_string(dir.join("validation_report.md")).expect("the report");
    let shipped = std::fs::read_to_string(crate::support::root().join("docs/validation_report.md")).expect("shipped");
    assert_eq!(written, shipped, "docs/validation_report.md is stale: run `nekton validate --out docs`");
    // Its figure, every check's error in units of its band, beside it (the same bytes as shipped).
    let figure = std::fs::read(dir.join("validation_errors.png")).expect("the figure");
    assert_eq!(&figure[..8], b"\x89PNG\r\n\x1a\n");
    let shipped_figure = std::fs::read(crate::support::root().join("docs/validation_errors.png")).expect("shipped");
    assert!(figure == shipped_figure, "docs/validation_errors.png is stale: run `nekton validate --out docs`");
    let summary = shipped.lines().nth(2).expect("the report's summary line");
    for page in ["README.md", "docs/reference.md"] {
        let text = std::fs::read_to_string(crate::support::root().join(page)).expect("the page");
        assert!(text.contains(summary), "{page} shows the report's summary: {summary}");
    }
    let (code, _, err) = nekton(&["validate", "--cases", "A1,Z9"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no case [\"Z9\"]; the cases are A1, A2"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every `#[test]` function under `dir` (recursively): (file, name, ignored).
fn test_functions(dir: &std::path::Path, out: &mut Vec<(std::path::PathBuf, String, bool)>) {
    for entry in std::fs::read_dir(dir).expect("a folder").map(|e| e.expect("an entry").path()) {
        if entry.is_dir() {
            test_functions(&entry, out);
        } else if entry.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&entry).expect("a source file");
            let (mut test, mut ignored) = (false, false);
            for line in text.lines().map(str::trim) {
                if line.starts_with("#[test]") {
                    test = true;
                } else if line.starts_with("#[ignore") {
                    ignored = true;
                } else if let Some(rest) = line.strip_prefix("fn ").or_else(|| line.strip_prefix("pub fn ")) {
                    if test {
                        let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                        out.push((entry.clone(), name, ignored));
                    }
                    (test, ignored) = (false, false);
                }
            }
        }
    }
}

#[test]
fn every_test_the_validation_page_names_exists_and_runs() {
    // docs/validation.md names the test of each case (`file.rs::name`, a table's file and function
    // cells, "unit test `name`") and files (`file.rs`, `file.rs:line`). Each named test must be a
    // `#[test]` of that file, not ignored unless .ci/run runs it with `--ignored`; each file must
    // exist (and reach the line).
    let root = crate::support::root();
    let page = std::fs::read_to_string(root.join("docs/validation.md")).expect("docs/validation.md");
    let ci = std::fs::read_to_string(root.join(".ci/run")).expect(".ci/run");
    let mut tests = Vec::new();
    for dir in ["tests/engine", "crates", "plugins"] {
        test_functions(&root.join(dir), &mut tests);
    }
    let file_of = |path: &str| if path.contains('/') { root.join(path) } else { root.join("tests/engine").join(path) };
    let ran_by_ci = |name: &str| {
        ci.lines().filter(|l| l.contains("-- --ignored")).any(|l| {
            l.split_whitespace().skip_while(|w| *w != "engine").nth(1).is_some_and(|filter| name.contains(filter))
        })
    };
    let mut problems = Vec::new();
    let check_test = |file: Option<&std::path::Path>, name: &str, problems: &mut Vec<String>| {
        let found: Vec<_> = tests.iter().filter(|(f, n, _)| n == name && file.is_none_or(|file| f == file)).collect();
        match found.first() {
            None => problems.push(format!(
                "no #[test] fn {name} in {}",
                file.map_or("the workspace".into(), |f| f.display().to_string())
            )),
            Some((_, _, true)) if !ran_by_ci(name) => {
                problems.push(format!("{name} is ignored and .ci/run does not run it"))
            }
            Some(_) => {}
        }
    };
    let mut named = 0;
    // Spans may cross a line break: pair the backticks over the whole page.
    let mut offset = 0;
    for (k, part) in page.split('`').enumerate() {
        let line_number = 1 + page[..offset].matches('\n').count();
        offset += part.len() + 1;
        let span = part.trim();
        if k % 2 == 0 || span.contains(char::is_whitespace) {
            continue;
        }
        if let Some((path, name)) = span.split_once("::") {
            if path.ends_with(".rs") {
                named += 1;
                check_test(Some(&file_of(path)), name, &mut problems);
            }
        } else if let Some((path, at)) = span.rsplit_once(':').or(Some((span, ""))).filter(|(p, _)| p.ends_with(".rs"))
        {
            let text = std::fs::read_to_string(file_of(path)).unwrap_or_default();
            if text.is_empty() {
                problems.push(format!("docs/validation.md:{line_number}: no file {path}"));
            } else if at.parse::<usize>().is_ok_and(|at| text.lines().count() < at) {
                problems.push(format!("docs/validation.md:{line_number}: {path} has no line {at}"));
            }
        }
    }
    // The table of which test asserts which case: `| case | `file` | `function` | asserted |`.
    for line in page.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() == 6 && cells[2].starts_with("`tests/") && cells[3].starts_with('`') {
            named += 1;
            check_test(Some(&file_of(cells[2].trim_matches('`'))), cells[3].trim_matches('`'), &mut problems);
        }
    }
    // "unit test `name`", "unit tests `a` and `b`", over line breaks.
    let flowing = page.split_whitespace().collect::<Vec<_>>().join(" ");
    for (at, _) in flowing.match_indices("unit test") {
        let words: Vec<&str> = flowing[at..].split('`').collect();
        if !matches!(words[0], "unit test " | "unit tests ") {
            continue;
        }
        let mut k = 1;
        while k < words.len() {
            named += 1;
            check_test(None, words[k], &mut problems);
            if !matches!(words.get(k + 1).map(|w| w.trim()), Some("and" | ",")) {
                break;
            }
            k += 2;
        }
    }
    assert!(named >= 40, "the page names its tests ({named} found)");
    assert!(problems.is_empty(), "docs/validation.md names tests that do not run:\n{}", problems.join("\n"));
}
