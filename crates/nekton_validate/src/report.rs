//! The Markdown report of a validation run.

use crate::{Band, Case, Check, ValidateError};
use std::fmt::Write;

/// A number as the report shows it: four significant digits.
fn shown(value: f64) -> String {
    if value == 0.0 {
        "0.000".to_owned()
    } else if (1e-3..1e5).contains(&value.abs()) {
        let digits = (3 - value.abs().log10().floor() as i32).clamp(0, 6) as usize;
        format!("{value:.digits$}")
    } else {
        format!("{value:.3e}")
    }
}

/// The report: a table of every check of every case run (case, quantity, source, expected,
/// simulated, error, band, verdict), and the cases that could not run. A relation between two
/// simulated numbers shows "ordering" or "agreement" as its expected value, both numbers as its
/// simulated one, and its claim's source.
#[must_use]
pub fn markdown(results: &[(&Case, Result<Vec<Check>, ValidateError>)]) -> String {
    let checks: Vec<(&Case, &Check)> = results
        .iter()
        .filter_map(|(c, r)| r.as_ref().ok().map(|checks| (*c, checks)))
        .flat_map(|(c, cs)| cs.iter().map(move |k| (c, k)))
        .collect();
    let failed = checks.iter().filter(|(_, k)| k.passed() == Some(false)).count();
    let printed = checks.iter().filter(|(_, k)| k.passed().is_none()).count();
    let broken: Vec<&(&Case, Result<Vec<Check>, ValidateError>)> = results.iter().filter(|(_, r)| r.is_err()).collect();
    let mut out = String::new();
    let _ = writeln!(out, "# Nekton validation report\n");
    let _ = writeln!(
        out,
        "{} checks in {} cases: {} pass, {failed} fail, {printed} printed (shown with their band, not held: a fit's own data, a stand-in input, or a number docs/validation.md says why it cannot meet), {} cases could not run. The cases are docs/validation.md's; `nekton validate` wrote this.\n",
        checks.len(),
        results.iter().map(|(c, _)| c.each_id().count()).sum::<usize>(),
        checks.len() - failed - printed,
        broken.len()
    );
    // What disagrees comes first: every check that fails, and every printed one outside its band,
    // the farthest first (in units of its band).
    let mut outside: Vec<&(&Case, &Check)> = checks
        .iter()
        .filter(|(_, k)| {
            k.passed() == Some(false) || (k.passed().is_none() && k.scaled_error().is_some_and(|e| e.abs() > 1.0))
        })
        .collect();
    outside.sort_by(|a, b| {
        let far = |k: &Check| k.scaled_error().map_or(f64::INFINITY, f64::abs);
        far(b.1).total_cmp(&far(a.1))
    });
    if !outside.is_empty() {
        let _ = writeln!(
            out,
            "## Outside their bands, the farthest first
"
        );
        table(&mut out, outside.iter().copied());
        let _ = writeln!(out, "\n## Every check\n");
    }
    table(&mut out, checks.iter());
    if !broken.is_empty() {
        let _ = writeln!(out, "\n## Cases that could not run\n");
        for (case, error) in broken {
            if let Err(e) = error {
                let _ = writeln!(out, "- {} ({}): {e}", case.ids, case.scenes);
            }
        }
    }
    out
}

/// A table of checks, one row each: case, quantity, source, expected, simulated, error, band,
/// verdict.
fn table<'a>(out: &mut String, checks: impl Iterator<Item = &'a (&'a Case, &'a Check)>) {
    let _ = writeln!(out, "| case | quantity | source | expected | simulated | error | band | verdict |");
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
    for (case, k) in checks {
        let (expected, simulated) = match k.band {
            Band::Holds => ("yes".to_owned(), (if k.simulated == 1.0 { "yes" } else { "no" }).to_owned()),
            Band::Within(..) => (String::new(), shown(k.simulated)),
            Band::Ordering => ("ordering".to_owned(), format!("{} < {}", shown(k.simulated), shown(k.expected))),
            Band::Agrees(_) => ("agreement".to_owned(), format!("{} vs {}", shown(k.simulated), shown(k.expected))),
            _ => (shown(k.expected), shown(k.simulated)),
        };
        let source = k.claim.unwrap_or(case.source);
        let cells = [k.case, &k.quantity, source, &expected, &simulated, &k.error_text(), &k.band_text(), k.verdict()];
        let cells: Vec<String> = cells.iter().map(|c| c.replace('|', "\\|")).collect();
        let _ = writeln!(out, "| {} |", cells.join(" | "));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_run(_: &nekton_scene::Registry) -> Result<Vec<Check>, ValidateError> {
        Ok(Vec::new())
    }

    /// A case of id X1 whose checks the test gives.
    const CASE: Case = Case { ids: "X1", title: "t", source: "s", scenes: "none", run: no_run };

    #[test]
    fn what_disagrees_comes_first_the_farthest_first() {
        let case = CASE;
        // Errors in units of the band: +0.5 (passes, not listed), +3, -2 (fails), +1.5.
        let checks = vec![
            Check::new("X1", "inside", 1.0, 1.05, Band::Relative(0.1)),
            Check::new("X1", "three bands", 1.0, 1.9, Band::Printed(0.3)),
            Check::new("X1", "failing", 1.0, 0.8, Band::Relative(0.1)),
            Check::new("X1", "one and a half", 1.0, 1.45, Band::Printed(0.3)),
        ];
        let text = markdown(&[(&case, Ok(checks))]);
        let every = text.find("## Every check").expect("the whole table follows");
        let at = |name: &str| text.find(&format!("| X1 | {name} |")).unwrap_or_else(|| panic!("{name}: {text}"));
        assert!(at("three bands") < at("failing") && at("failing") < at("one and a half"), "{text}");
        assert!(at("one and a half") < every && at("inside") > every, "{text}");
    }

    #[test]
    fn a_failing_check_is_counted_and_marked() {
        let case = CASE;
        let checks = vec![
            Check::new("X1", "a |b|", 1.0, 1.5, Band::Relative(0.1)),
            Check::new("X1", "c", 1.0, 1.05, Band::Relative(0.1)),
        ];
        let text = markdown(&[(&case, Ok(checks))]);
        assert!(text.contains("2 checks in 1 cases: 1 pass, 1 fail, 0 printed"), "{text}");
        assert!(text.contains("| X1 | a \\|b\\| | s | 1.000 | 1.500 | +50.00 % | +-10 % | FAIL |"), "{text}");
        let relations = vec![
            Check::ordering("X1", "d", 2.0, 3.0, "paper 9, p. 4"),
            Check::agrees("X1", "e", 2.0, 2.5, 0.1, "the same momentum two ways"),
        ];
        let text = markdown(&[(&case, Ok(relations))]);
        assert!(text.contains("| X1 | d | paper 9, p. 4 | ordering | 2.000 < 3.000 |  | ordering | pass |"), "{text}");
        assert!(
            text.contains(
                "| X1 | e | the same momentum two ways | agreement | 2.500 vs 2.000 | +25.00 % | agree +-10 % | FAIL |"
            ),
            "{text}"
        );
    }

    #[test]
    fn numbers_show_four_significant_digits() {
        assert_eq!(shown(0.25), "0.2500");
        assert_eq!(shown(1.4817), "1.482");
        assert_eq!(shown(12.29e-4), "0.001229");
        assert_eq!(shown(5.916e-4), "5.916e-4");
        assert_eq!(shown(42.4), "42.40");
        assert_eq!(shown(0.0), "0.000");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(-2.5e7), "-2.500e7");
    }
}
