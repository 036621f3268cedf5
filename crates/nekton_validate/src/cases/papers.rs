//! Cases B1, B2, B4 and C1, C2: behaviour every credible swimmer model shows, and papers 000's and
//! 003's results (docs/validation.md, sections B and C); paper 002's rower is in `rower`, paper
//! 004's sea lion in `sealion`. The papers' values are literals from their tables.

use crate::run::{load, run_scene};
use crate::{Band, Check, ValidateError};
use nekton_core::{Engine, RobotSummary};
use nekton_scene::Registry;

/// The first robot's summary after a shipped scene's run with values set.
pub(super) fn summary(
    registry: &Registry,
    path: &'static str,
    sets: &[(&str, String)],
) -> Result<RobotSummary, ValidateError> {
    let engine = run_scene(registry, path, sets)?;
    engine.summaries().into_iter().next().ok_or(ValidateError::Missing { what: format!("a robot in {path}") })
}

pub(super) fn missing(what: &str) -> ValidateError {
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

/// C2: rigid-body fitting errs less than curve fitting for Table 4's 1 to 4 links.
pub(crate) fn c2(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    // Paper 000, Table 4: the rigid-body method's linear and square errors (eqs. 8-9) are below
    // curve fitting's for every number of links. The wave is the scene's; the ratios are Table
    // 4's (1; 1:0.5; 1:0.75:0.5; 1:0.8:0.4:0.2) scaled to the scene's 0.2 m oscillating part.
    use nekton_core::gait::{Fitting, mean_errors};
    let engine = load(registry, "scenes/p000_three_link_fish.ron", &[])?;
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
    let mut engine = load(registry, path, &[])?;
    let dry_mass: f64 = engine.scene().robots.first().map(|r| r.links.iter().map(|l| l.mass).sum()).unwrap_or(f64::NAN);
    let targets = |e: &Engine| -> Vec<f64> {
        e.robot_reports().first().map(|r| r.joints.iter().skip(1).map(|j| j.target.angle).collect()).unwrap_or_default()
    };
    let mut previous = targets(&engine);
    let mut largest: f64 = 0.0;
    for _ in 0..engine.scene_steps() {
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
