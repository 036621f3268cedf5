//! Cases C4-C6: paper 004's SEAMOUR, fitted to the robot's first two cycles and held to the rest
//! (docs/validation.md, docs/calibration.md "The sea lion"). The paper's values are literals from
//! its Tables II and III and sections 3.2, 3.6, 3.10 and 3.11.

use super::papers::missing;
use crate::run::{load, run_scene, run_through};
use crate::{Band, Check, ValidateError};
use nekton_scene::Registry;

/// Paper 004's Table II (max |V|) and Table III (final pitch, max and mean pitch rate) for the
/// characteristic stroke's robot, cycles 1 to 3: (quantity, unit, the robot's value, the source
/// with the paper's model's value).
const C4_TABLES: [[(&str, &str, f64, &str); 4]; 3] = [
    [
        ("max |V|", "m/s", 0.33, "paper 004, Table II, CS robot (its model 0.21)"),
        ("final pitch", "deg", 16.89, "paper 004, Table III, CS robot (its model 12.02)"),
        ("max pitch rate", "deg/s", 22.62, "paper 004, Table III, CS robot (its model 10.93)"),
        ("mean pitch rate", "deg/s", 5.81, "paper 004, Table III, CS robot (its model 4.68)"),
    ],
    [
        ("max |V|", "m/s", 0.37, "paper 004, Table II, CS robot (its model 0.32)"),
        ("final pitch", "deg", 29.43, "paper 004, Table III, CS robot (its model 30.65)"),
        ("max pitch rate", "deg/s", 14.85, "paper 004, Table III, CS robot (its model 8.95)"),
        ("mean pitch rate", "deg/s", 4.31, "paper 004, Table III, CS robot (its model 6.17)"),
    ],
    [
        ("max |V|", "m/s", 0.36, "paper 004, Table II, CS robot (its model 0.39)"),
        ("final pitch", "deg", 42.16, "paper 004, Table III, CS robot (its model 35.15)"),
        ("max pitch rate", "deg/s", 15.16, "paper 004, Table III, CS robot (its model 4.35)"),
        ("mean pitch rate", "deg/s", 4.82, "paper 004, Table III, CS robot (its model 1.71)"),
    ],
];

/// Table II's mean |V| of the stroke with pelvis actuation, per cycle, as sources.
const PELVIS_MEAN_SPEED: [&str; 3] = [
    "paper 004, Table II, CS with pelvis robot (its model 0.11)",
    "paper 004, Table II, CS with pelvis robot (its model 0.27)",
    "paper 004, Table II, CS with pelvis robot (its model 0.36)",
];

/// Tables II and III for the stroke with pelvis actuation, as [`C4_TABLES`].
const C4_PELVIS_TABLES: [[(&str, &str, f64, &str); 4]; 3] = [
    [
        ("max |V|", "m/s", 0.35, "paper 004, Table II, CS with pelvis robot (its model 0.22)"),
        ("final pitch", "deg", 8.04, "paper 004, Table III, CS with pelvis robot (its model 1.58)"),
        ("max pitch rate", "deg/s", 17.56, "paper 004, Table III, CS with pelvis robot (its model 24.39)"),
        ("mean pitch rate", "deg/s", 2.73, "paper 004, Table III, CS with pelvis robot (its model 0.81)"),
    ],
    [
        ("max |V|", "m/s", 0.38, "paper 004, Table II, CS with pelvis robot (its model 0.35)"),
        ("final pitch", "deg", 5.63, "paper 004, Table III, CS with pelvis robot (its model 3.15)"),
        ("max pitch rate", "deg/s", 16.72, "paper 004, Table III, CS with pelvis robot (its model 21.77)"),
        ("mean pitch rate", "deg/s", -0.86, "paper 004, Table III, CS with pelvis robot (its model 0.87)"),
    ],
    [
        ("max |V|", "m/s", 0.38, "paper 004, Table II, CS with pelvis robot (its model 0.42)"),
        ("final pitch", "deg", 0.94, "paper 004, Table III, CS with pelvis robot (its model -1.88)"),
        ("max pitch rate", "deg/s", 18.43, "paper 004, Table III, CS with pelvis robot (its model 23.73)"),
        ("mean pitch rate", "deg/s", -1.61, "paper 004, Table III, CS with pelvis robot (its model -1.37)"),
    ],
];

/// How a run's cycles are held to a paper's per-cycle rows.
#[derive(Clone, Copy)]
enum Held {
    /// Cycles before this one (by index) are the fit's data, printed and marked so; the rest are
    /// held to +-30 %.
    FittedBefore(usize),
    /// Every cycle printed, the quantity's name followed by this note.
    Printed(&'static str),
}

/// One C4 check per number of `tables` (per cycle: max |V|, final pitch, max and mean pitch
/// rate), against the run's cycles.
fn table_checks(
    cycles: &[nekton_core::CycleRecord],
    tables: &[[(&str, &str, f64, &'static str); 4]; 3],
    held: Held,
) -> Vec<Check> {
    let mut checks = Vec::new();
    for (c, rows) in cycles.iter().zip(tables) {
        let ours = [c.max_speed, c.final_pitch_deg, c.max_pitch_rate_deg_s, c.mean_pitch_rate_deg_s];
        let (note, band) = match held {
            Held::FittedBefore(n) if c.index < n => (FIT_DATA, Band::Printed(0.3)),
            Held::FittedBefore(_) => ("", Band::Relative(0.3)),
            Held::Printed(note) => (note, Band::Printed(0.3)),
        };
        for (&(quantity, unit, robot, source), simulated) in rows.iter().zip(ours) {
            let name = format!("{quantity} in cycle {}, {unit}{note}", c.index + 1);
            let mut check = Check::new("C4", name, robot, simulated, band);
            check.claim = Some(source);
            checks.push(check);
        }
    }
    checks
}

/// The cycles the sea lion's four values are fitted to (`scripts/calibrate_sealion.sh`).
const FITTED_CYCLES: usize = 2;

/// The fitted cycles' quantity note: the fit's data are printed, not held.
const FIT_DATA: &str = " (fitted to it)";

/// C4 and C5: SEAMOUR's characteristic stroke, three cycles. Its four unknown values are fitted
/// to cycles 1 and 2 (`scripts/calibrate_sealion.sh`), so those are printed; cycle 3, the surge
/// and the heave are held out and asserted.
pub(crate) fn c4_c5(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let engine = run_scene(registry, "scenes/p004_sealion.ron", &[])?;
    let (_, cycles) = engine.cycles().into_iter().next().ok_or_else(|| missing("SEAMOUR's cycles"))?;
    let mut checks = vec![Check::holds("C4", "three whole cycles of 3 s", cycles.len() == 3)];
    for (c, paper) in cycles.iter().zip([0.15, 0.26, 0.27]) {
        let (note, band) =
            if c.index < FITTED_CYCLES { (FIT_DATA, Band::Printed(0.3)) } else { ("", Band::Relative(0.3)) };
        checks.push(Check::new(
            "C4",
            format!("mean |V| in cycle {}, m/s{note}", c.index + 1),
            paper,
            c.mean_speed,
            band,
        ));
    }
    // Every other number Tables II and III give for the characteristic stroke's robot, each with
    // the paper's own model beside it in its source; the angles continuous along the run.
    checks.extend(table_checks(&cycles, &C4_TABLES, Held::FittedBefore(FITTED_CYCLES)));
    let surge: f64 = cycles.iter().map(|c| c.surge).sum();
    checks.push(Check::new("C5", "surge after three cycles, m", 1.79, surge, Band::Relative(0.2)));
    let heave: f64 = cycles.iter().map(|c| c.heave).sum();
    let mut heave_check = Check::new("C5", "heave after three cycles, m", 0.73, heave, Band::Relative(0.4));
    heave_check.claim = Some("paper 004, section 3.2: the robot 0.73 m (its model 0.57 m)");
    checks.push(heave_check);
    // The same rows of the stroke with pelvis actuation, printed: the paper gives no pelvis
    // trajectory in numbers, so the scene's is a stand-in (a 30 deg step, its comment says why).
    let pelvis = run_scene(registry, "scenes/p004_sealion_pelvis.ron", &[])?;
    let (_, pelvis_cycles) = pelvis.cycles().into_iter().next().ok_or_else(|| missing("the pelvis run's cycles"))?;
    for (c, paper) in pelvis_cycles.iter().zip([0.16, 0.27, 0.29]) {
        let mut check = Check::new(
            "C4",
            format!("mean |V| in cycle {}, m/s (with the stand-in pelvis)", c.index + 1),
            paper,
            c.mean_speed,
            Band::Printed(0.3),
        );
        check.claim = Some(PELVIS_MEAN_SPEED[c.index.min(2)]);
        checks.push(check);
    }
    checks.extend(table_checks(&pelvis_cycles, &C4_PELVIS_TABLES, Held::Printed(" (with the stand-in pelvis)")));
    let pelvis_surge: f64 = pelvis_cycles.iter().map(|c| c.surge).sum();
    let mut surge_check = Check::new(
        "C5",
        "surge after three cycles, m (with the stand-in pelvis)",
        2.09,
        pelvis_surge,
        Band::Printed(0.2),
    );
    surge_check.claim = Some("paper 004, section 3.6: the robot 2.09 m with pelvis actuation (its model 2.10 m)");
    checks.push(surge_check);
    // Mirror symmetry keeps the body's left axis where it was and its path in the x-z plane.
    let body = engine.link_state("seamour", "main_body").ok_or_else(|| missing("SEAMOUR's main body"))?;
    let left = body.rotation.as_dquat() * glam::DVec3::Y;
    checks.push(Check::holds(
        "C4",
        "a mirror-symmetric stroke keeps the body's left axis (within 1 deg) and its path in the x-z plane (within 1 mm)",
        left.angle_between(glam::DVec3::Y).to_degrees() < 1.0 && body.position.y.abs() < 1e-3,
    ));
    Ok(checks)
}

/// A manoeuvre: its scene, the angle it turns and the robot's three numbers with their sources.
type Manoeuvre = (&'static str, &'static str, [(f64, &'static str); 3]);

/// Paper 004's manoeuvres over their 4 s (sections 3.10-3.11): the robot's final angle and its
/// maximum and mean rate, with their sources (the pitch manoeuvre's rates are given against its
/// model's: "about 4 % higher" than 41.17 and "approximately 6 % lower" than 11.27 deg/s).
const C6_MANOEUVRES: [Manoeuvre; 2] = [
    (
        "scenes/p004_sealion_pitch_manoeuvre.ron",
        "pitch",
        [
            (42.40, "paper 004, section 3.10: the robot 42.40 deg (its model 44.27)"),
            (42.8, "paper 004, section 3.10: the robot about 4 % above its model's 41.17 deg/s"),
            (10.6, "paper 004, section 3.10: the robot about 6 % below its model's 11.27 deg/s"),
        ],
    ),
    (
        "scenes/p004_sealion_yaw_manoeuvre.ron",
        "yaw",
        [
            (34.80, "paper 004, section 3.11: the robot 34.80 deg (its model 35.84)"),
            (24.63, "paper 004, section 3.11: the robot 24.63 deg/s (its model 24.67)"),
            (8.70, "paper 004, section 3.11: the robot 8.70 deg/s (its model 8.10)"),
        ],
    ),
];

/// C6: SEAMOUR's head and pelvis manoeuvres, held out of the fit: the yaw manoeuvre asserted at
/// +-25 %; the pitch manoeuvre printed (the fitted righting moment holds the body near level:
/// docs/sealion.md, "What pitches SEAMOUR").
pub(crate) fn c6(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let mut checks = Vec::new();
    for (path, kind, paper) in C6_MANOEUVRES {
        let mut engine = load(registry, path, &[])?;
        run_through(&mut engine, path)?;
        let (_, cycles) = engine.cycles().into_iter().next().ok_or_else(|| missing("the manoeuvre's cycle"))?;
        let c = cycles.first().ok_or_else(|| missing("the manoeuvre's 4 s"))?;
        let ours = if kind == "pitch" {
            [c.final_pitch_deg, c.max_pitch_rate_deg_s, c.mean_pitch_rate_deg_s]
        } else {
            [c.final_yaw_deg, c.peak_yaw_rate_deg_s, c.mean_yaw_rate_deg_s]
        };
        let band = if kind == "pitch" { Band::Printed(0.25) } else { Band::Relative(0.25) };
        let names = [
            format!("final |{kind}| after the {kind} manoeuvre's 4 s, deg"),
            format!("max |{kind} rate| over the {kind} manoeuvre's 4 s, deg/s"),
            format!("mean |{kind} rate| over the {kind} manoeuvre's 4 s, deg/s"),
        ];
        for ((name, (robot, source)), simulated) in names.into_iter().zip(paper).zip(ours) {
            let mut check = Check::new("C6", name, robot, simulated.abs(), band);
            check.claim = Some(source);
            checks.push(check);
        }
        checks.push(Check::holds(
            "C6",
            format!("the {kind} manoeuvre turns the robot by more than 1 deg"),
            ours[0].abs() > 1.0,
        ));
    }
    Ok(checks)
}
