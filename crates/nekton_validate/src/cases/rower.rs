//! Cases C3 and B3: paper 002's labriform rower at every stroke ratio, beside the paper's
//! experiment (docs/validation.md). The paper's values are literals from its text and tables.

use super::papers::missing;
use crate::run::{load, steps};
use crate::{Band, Check, ValidateError};
use nekton_scene::Registry;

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
    let mut engine = load(registry, path, &sets)?;
    let mut speeds = Vec::new();
    for _ in 0..engine.scene_steps() {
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
