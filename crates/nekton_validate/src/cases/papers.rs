//! Cases B1-B4 and C1-C6: behaviour every credible swimmer model shows, and the papers' results
//! (docs/validation.md, sections B and C). The papers' values are literals from their tables.

use crate::run::{load, run_scene, run_through, steps};
use crate::{Band, Check, ValidateError};
use nekton_core::{Engine, RobotSummary};
use nekton_scene::Registry;

/// The first robot's summary after a shipped scene's run with values set.
fn summary(registry: &Registry, path: &'static str, sets: &[(&str, String)]) -> Result<RobotSummary, ValidateError> {
    let engine = run_scene(registry, path, sets)?;
    engine.summaries().into_iter().next().ok_or(ValidateError::Missing { what: format!("a robot in {path}") })
}

fn missing(what: &str) -> ValidateError {
    ValidateError::Missing { what: what.to_owned() }
}

/// C1 with B1 and B2: paper 000's fish swept in tail-beat frequency.
pub(crate) fn c1_b1_b2(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    // C1 (paper 000, Table 3, after link optimisation): 0.17 / 0.25 / 0.32 m/s at 0.5 / 1.0 /
    // 1.5 Hz; band +-30 % at 1.0 and 1.5 Hz; 0.5 Hz printed (0.85 body lengths a beat, past what
    // carangiform swimmers reach). B1: with A/L in [0.1, 0.3] (its precondition), St in [0.2, 0.4].
    // B2: the speed rises with frequency, on past the table to 2 Hz.
    let paper = [
        (0.5, Some(0.17)),
        (0.75, None),
        (1.0, Some(0.25)),
        (1.25, None),
        (1.5, Some(0.32)),
        (1.75, None),
        (2.0, None),
    ];
    let mut checks = Vec::new();
    let mut speeds = Vec::new();
    for (f, expected) in paper {
        let s =
            summary(registry, "scenes/p000_three_link_fish.ron", &[("robots[fish000].gait.frequency", f.to_string())])?;
        let (st, al) = (s.strouhal.ok_or_else(|| missing("St"))?, s.amplitude_ratio.ok_or_else(|| missing("A/L"))?);
        if let Some(u) = expected {
            let mut check = Check::new("C1", format!("U at {f} Hz, m/s"), u, s.forward_speed, Band::Relative(0.3));
            if f == 0.5 {
                check.band = Band::Printed(0.3);
                check.claim = Some(
                    "paper 000, Table 3: 0.17 m/s at 0.5 Hz is 0.85 body lengths a beat, where carangiform \
                     swimmers make 0.5-0.7 (Nekton: 0.63 at every frequency)",
                );
            }
            checks.push(check);
        }
        checks.push(Check::new("B1", format!("A/L at {f} Hz (the precondition)"), 0.2, al, Band::Within(0.1, 0.3)));
        checks.push(Check::new("B1", format!("St at {f} Hz"), 0.3, st, Band::Within(0.2, 0.4)));
        speeds.push(s.forward_speed);
    }
    checks.push(Check::holds("B2", "U rises with frequency, 0.5 to 2 Hz", speeds.windows(2).all(|w| w[1] > w[0])));
    // Table 3's "before optimisation" speeds, printed beside a robot of equal links over the same
    // 0.2 m (sweeps/p000_links_equal.ron): the paper does not give its unoptimised lengths.
    let equal = |f: f64| {
        let third = "0.066667".to_owned();
        summary(
            registry,
            "scenes/p000_three_link_fish.ron",
            &[
                ("robots[fish000].params.segments[0].length", third.clone()),
                ("robots[fish000].params.segments[1].length", third.clone()),
                ("robots[fish000].params.caudal_fin.chord", third),
                ("robots[fish000].gait.frequency", f.to_string()),
            ],
        )
    };
    for (f, before) in [(0.5, 0.14), (1.0, 0.19), (1.5, 0.25)] {
        let name = format!("U at {f} Hz with equal links (a stand-in for the unoptimised ones), m/s");
        let mut check = Check::new("C1", name, before, equal(f)?.forward_speed, Band::Printed(0.3));
        check.claim = Some("paper 000, Table 3, linear fit before optimisation (its link lengths are not given)");
        checks.push(check);
    }
    Ok(checks)
}

/// Paper 002's experiment, its Figs. 22-29 as its text reads them: the peak forward speed at each
/// R_F (m/s) and the figure's source.
const P002_PEAKS: [(f64, f64, &str); 4] = [
    (2.0, 0.038, "paper 002, Fig. 22 (experiment): about 3.8 cm/s"),
    (3.0, 0.054, "paper 002, Fig. 24 (experiment): the highest speed about 5.4 cm/s"),
    (4.0, 0.042, "paper 002, Fig. 26 (experiment): about 4.2 cm/s"),
    (5.0, 0.058, "paper 002, Fig. 28 (experiment): about 5.8 cm/s in the power stroke"),
];

/// The rower of paper 002 at one stroke ratio: its cycle-mean speed, the mean over whole cycles
/// of each cycle's highest root speed, and its lowest root speed after settling, m/s.
struct Rowed {
    speed: f64,
    peak: f64,
    slowest: f64,
}

/// Runs the shipped rower at stroke ratio `ratio`, with the fins' cup replaced by `cup` if given.
fn rowed(registry: &Registry, ratio: f64, cup: Option<&str>) -> Result<Rowed, ValidateError> {
    let path = "scenes/p002_labriform_rower.ron";
    let mut sets = vec![("robots[rower].gait.ratio", format!("{ratio:?}"))];
    sets.extend(cup.map(|c| ("robots[rower].params.fin.cupped", c.to_owned())));
    let (scene, mut engine) = load(registry, path, &sets)?;
    let mut speeds = Vec::new();
    for _ in 0..(scene.duration / scene.settings.dt).round() as u64 {
        steps(&mut engine, 1, path)?;
        let body = engine.link_state("rower", "body").ok_or_else(|| missing("the rower's body"))?;
        speeds.push((engine.time(), f64::from(body.linear_velocity.length())));
    }
    let summary = engine.summaries().into_iter().next().ok_or_else(|| missing("the rower"))?;
    let (_, cycles) = engine.cycles().into_iter().next().ok_or_else(|| missing("the rower's cycles"))?;
    let first = cycles.first().ok_or_else(|| missing("a whole cycle of the rower"))?;
    let peak = cycles.iter().map(|c| c.max_speed).sum::<f64>() / cycles.len() as f64;
    let slowest = speeds.iter().filter(|(t, _)| *t > first.start).map(|&(_, v)| v).fold(f64::INFINITY, f64::min);
    Ok(Rowed { speed: summary.forward_speed, peak, slowest })
}

/// C3 with B3: paper 002's rower at R_F = 1 to 5, beside the paper's experiment.
pub(crate) fn c3_b3(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    // C3 (paper 002, Table III): 0.0735 m/s at R_F = 3, the cycle-mean speed; +-40 %. Table III
    // does not say how it was taken, and it is above every speed of the paper's own figures, which
    // read peaks: those are printed beside the rower's peaks, R_F = 5's recovery beside its
    // slowest. B3: |U(R_F = 1)| < 0.2 U(R_F = 3) with the fins as shipped (cupped) and flat.
    let even = rowed(registry, 1.0, None)?;
    let fast = rowed(registry, 3.0, None)?;
    let flat = "(power: 1.0, recovery: 1.0)";
    let (flat_even, flat_fast) = (rowed(registry, 1.0, Some(flat))?, rowed(registry, 3.0, Some(flat))?);
    let mut checks = vec![
        Check::new("C3", "U at R_F = 3, m/s", 0.0735, fast.speed, Band::Relative(0.4)),
        Check::new(
            "B3",
            "|U(R_F = 1)| / U(R_F = 3), the fins as shipped (cupped)",
            0.2,
            (even.speed / fast.speed).abs(),
            Band::Below,
        ),
        Check::new(
            "B3",
            "|U(R_F = 1)| / U(R_F = 3), the fins flat (their cup off)",
            0.2,
            (flat_even.speed / flat_fast.speed).abs(),
            Band::Below,
        ),
    ];
    for (ratio, paper, source) in P002_PEAKS {
        let other = if ratio == 3.0 { None } else { Some(rowed(registry, ratio, None)?) };
        let run = other.as_ref().unwrap_or(&fast);
        let mut check = Check::new(
            "C3",
            format!("peak speed per cycle at R_F = {ratio}, m/s"),
            paper,
            run.peak,
            Band::Printed(0.4),
        );
        check.claim = Some(source);
        checks.push(check);
        if ratio == 5.0 {
            let mut check = Check::new("C3", "slowest speed at R_F = 5, m/s", 0.028, run.slowest, Band::Printed(0.4));
            check.claim = Some("paper 002, Fig. 28 (experiment): 2.8 cm/s in the recovery stroke");
            checks.push(check);
        }
    }
    Ok(checks)
}

/// `(U, COT)` of a p003 robot at gait frequency `f`.
fn speed_and_cost(registry: &Registry, path: &'static str, robot: &str, f: f64) -> Result<(f64, f64), ValidateError> {
    let s = summary(registry, path, &[(&format!("robots[{robot}].gait.frequency"), f.to_string())])?;
    Ok((s.forward_speed, s.cost_of_transport.ok_or_else(|| missing("a cost of transport"))?))
}

/// Linear interpolation of `(U, COT)` points at speed `u`.
fn cost_at(points: &[(f64, f64)], u: f64) -> Option<f64> {
    points
        .windows(2)
        .find(|w| (w[0].0 - u) * (w[1].0 - u) <= 0.0)
        .map(|w| w[0].1 + (u - w[0].0) / (w[1].0 - w[0].0) * (w[1].1 - w[0].1))
}

/// B4: paper 003's carangiform robot is the cheaper at one speed.
pub(crate) fn b4(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    // Each robot swept at 0.75, 1.0, 1.25, 1.5 Hz; the COT of each interpolated at the middle of
    // the speed range the two sweeps share.
    let frequencies = [0.75, 1.0, 1.25, 1.5];
    let sweep = |path, robot| -> Result<Vec<(f64, f64)>, ValidateError> {
        frequencies.iter().map(|&f| speed_and_cost(registry, path, robot, f)).collect()
    };
    let ang = sweep("scenes/p003_anguilliform.ron", "anguilliform")?;
    let car = sweep("scenes/p003_carangiform.ron", "carangiform")?;
    let rising = |p: &[(f64, f64)]| p.windows(2).all(|w| w[1].0 > w[0].0);
    let (lo, hi) = (ang[0].0.max(car[0].0), ang[3].0.min(car[3].0));
    let mut checks = vec![
        Check::holds("B4", "speed rises with frequency in both sweeps", rising(&ang) && rising(&car)),
        Check::holds("B4", "the sweeps share a speed range", lo < hi),
    ];
    let u = 0.5 * (lo + hi);
    if let (Some(a), Some(c)) = (cost_at(&ang, u), cost_at(&car, u)) {
        checks.push(Check::ordering(
            "B4",
            format!("COT at {u:.4} m/s: carangiform < anguilliform"),
            c,
            a,
            "paper 003, Discussion: the carangiform robot's energy consumption is low, the anguilliform's high",
        ));
    }
    Ok(checks)
}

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

/// Paper 004's manoeuvres over their 4 s (sections 3.10-3.11): the robot's final angle and its
/// maximum and mean rate, with their sources (the pitch manoeuvre's rates are given against its
/// model's: "about 4 % higher" than 41.17 and "approximately 6 % lower" than 11.27 deg/s).
/// A manoeuvre: its scene, the angle it turns and the robot's three numbers with their sources.
type Manoeuvre = (&'static str, &'static str, [(f64, &'static str); 3]);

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
        let (scene, mut engine) = load(registry, path, &[])?;
        run_through(&scene, &mut engine, path)?;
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

/// C2: rigid-body fitting errs less than curve fitting for Table 4's 1 to 4 links.
pub(crate) fn c2(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    // Paper 000, Table 4: the rigid-body method's linear and square errors (eqs. 8-9) are below
    // curve fitting's for every number of links. The wave is the scene's; the ratios are Table
    // 4's (1; 1:0.5; 1:0.75:0.5; 1:0.8:0.4:0.2) scaled to the scene's 0.2 m oscillating part.
    use nekton_core::gait::{Fitting, mean_errors};
    let (_, engine) = load(registry, "scenes/p000_three_link_fish.ron", &[])?;
    let Some(nekton_core::Gait::BodyWave { wave, .. }) = engine.gait("fish000") else {
        return Err(missing("fish000's body wave"));
    };
    // Each row's claim carries Table 4's numbers for it (curve fitting against rigid-body fitting,
    // linear then square error, no units in the paper): the ordering is what is held.
    let rows: [(Vec<f64>, &str, &str); 4] = [
        (
            vec![1.0],
            "paper 000, Table 4, 1 link: linear 282 (curve) > -31 (rigid body)",
            "paper 000, Table 4, 1 link: square 117 (curve) > 74 (rigid body)",
        ),
        (
            vec![1.0, 0.5],
            "paper 000, Table 4, 2 links: linear 299 (curve) > -18 (rigid body)",
            "paper 000, Table 4, 2 links: square 135 (curve) > 86 (rigid body)",
        ),
        (
            vec![1.0, 0.75, 0.5],
            "paper 000, Table 4, 3 links: linear 244 (curve) > -10 (rigid body)",
            "paper 000, Table 4, 3 links: square 116 (curve) > 75 (rigid body)",
        ),
        (
            vec![1.0, 0.8, 0.4, 0.2],
            "paper 000, Table 4, 4 links: linear 169 (curve) > 11 (rigid body)",
            "paper 000, Table 4, 4 links: square 71 (curve) > 42 (rigid body)",
        ),
    ];
    let mut checks = Vec::new();
    for (ratios, linear_claim, square_claim) in rows {
        let total: f64 = ratios.iter().sum();
        let lengths: Vec<f64> = ratios.iter().map(|r| 0.2 * r / total).collect();
        let (lc, sc) = mean_errors(wave, &lengths, Fitting::Curve, 64);
        let (lr, sr) = mean_errors(wave, &lengths, Fitting::RigidBody, 64);
        let n = match ratios.len() {
            1 => "1 link".to_owned(),
            n => format!("{n} links"),
        };
        checks.push(Check::ordering(
            "C2",
            format!("{n}: linear error, rigid-body fitting < curve fitting, m^2"),
            lr,
            lc,
            linear_claim,
        ));
        checks.push(Check::ordering(
            "C2",
            format!("{n}: square error, rigid-body fitting < curve fitting, m^3"),
            sr,
            sc,
            square_claim,
        ));
    }
    Ok(checks)
}

/// B5: a smooth switch from anguilliform to carangiform, and a cheaper carangiform mode.
pub(crate) fn b5(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    // The switch at 30 s over 2 s, the fin deploying: the largest change of a joint target in one
    // step stays below 0.01 rad (the fastest target moves 2 pi f A = 4.4 rad/s, 4.4e-3 rad a
    // step; a jump would be tenths of a radian); the cost of transport of the cycles after 40 s
    // is below that of the cycles ending by 30 s.
    let path = "scenes/p003_combined.ron";
    let (scene, mut engine) = load(registry, path, &[])?;
    let dry_mass: f64 = scene.robots.first().map(|r| r.links.iter().map(|l| l.mass).sum()).unwrap_or(f64::NAN);
    let targets = |e: &Engine| -> Vec<f64> {
        e.robot_reports().first().map(|r| r.joints.iter().skip(1).map(|j| j.target.angle).collect()).unwrap_or_default()
    };
    let mut previous = targets(&engine);
    let mut largest: f64 = 0.0;
    for _ in 0..(scene.duration / scene.settings.dt).round() as u64 {
        crate::run::steps(&mut engine, 1, path)?;
        let now = targets(&engine);
        largest = previous.iter().zip(&now).map(|(a, b)| (a - b).abs()).fold(largest, f64::max);
        previous = now;
    }
    let (_, cycles) = engine.cycles().into_iter().next().ok_or_else(|| missing("the robot's cycles"))?;
    let cost = |keep: &dyn Fn(&nekton_core::CycleRecord) -> bool| {
        let (work, surge) =
            cycles.iter().filter(|c| keep(c)).fold((0.0, 0.0), |(w, s), c| (w + c.positive_work, s + c.surge));
        work / (dry_mass * 9.81 * surge)
    };
    let (before, after) = (cost(&|c| c.end <= 30.0), cost(&|c| c.start >= 40.0));
    Ok(vec![
        Check::new("B5", "largest change of a joint target in one step, rad", 0.01, largest, Band::Below),
        Check::ordering(
            "B5",
            "COT: after the switch to carangiform (from 40 s) < before it (to 30 s)",
            after,
            before,
            "paper 003, Discussion: the combined robot preserves its power in carangiform mode",
        ),
    ])
}
