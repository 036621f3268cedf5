//! `nekton optimise-links`: the link-length ratio that fits a robot's body wave best, for each
//! number of links asked for, in paper 000's Table 4 layout, beside the robot's own lengths.

mod args;

pub use args::{ErrorArg, FittingArg, LinksArgs};

use crate::CliError;
use anyhow::{Result, anyhow, bail};
use nekton_core::Gait;
use nekton_core::gait::{BodyWave, Fitting, LinkError, LinkOrder, errors_of, optimise_lengths};
use nekton_scene::{Registry, load_scene_with};

/// Most rows one command prints.
const MAX_ROWS: usize = 12;

/// `a:b:c`, each to `digits` decimals.
fn joined(values: &[f64], digits: usize) -> String {
    values.iter().map(|v| format!("{v:.digits$}")).collect::<Vec<_>>().join(":")
}

/// Lengths as Table 4's ratio: the first link 1.
fn ratio(lengths: &[f64]) -> String {
    let first = lengths.first().copied().unwrap_or(1.0);
    let r: Vec<f64> = lengths.iter().map(|l| l / first).collect();
    joined(&r, 2)
}

/// One row: the number of links, the ratio, the lengths, both errors of both methods.
fn row(label: &str, lengths: &[f64], wave: &BodyWave) -> String {
    let ((lc, lr), (sc, sr)) = errors_of(wave, lengths);
    format!(
        "{label:<6} {:<22} {:<28} {lc:>10.3e} {lr:>11.3e} {sc:>11.3e} {sr:>11.3e}",
        ratio(lengths),
        joined(lengths, 4)
    )
}

/// The robot's body wave, fitting and own lengths.
fn body_wave(args: &LinksArgs, registry: &Registry) -> Result<(String, BodyWave, Fitting, Vec<f64>)> {
    let scene = load_scene_with(&args.scene.to_string_lossy(), registry, &args.set)?;
    let engine = scene.build_engine()?;
    let names: Vec<String> = engine.summaries().into_iter().map(|s| s.name).collect();
    let wanted: Vec<&String> = match &args.robot {
        Some(name) if !names.contains(name) => {
            bail!("{}: no robot `{name}`; its robots are {}", args.scene.display(), names.join(", "))
        }
        Some(name) => vec![name],
        None => names.iter().collect(),
    };
    for name in wanted {
        if let Some(Gait::BodyWave { wave, fitting, lengths, .. }) = engine.gait(name) {
            return Ok((name.clone(), *wave, *fitting, lengths.clone()));
        }
    }
    Err(match &args.robot {
        Some(name) => {
            anyhow!("{}: robot `{name}`: its gait is not a BodyWave, which optimise-links fits", args.scene.display())
        }
        None => anyhow!("{}: no robot has a BodyWave gait, which optimise-links fits", args.scene.display()),
    })
}

fn optimise(args: &LinksArgs, registry: &Registry) -> Result<Vec<String>> {
    if args.links.is_empty() || args.links.len() > MAX_ROWS {
        bail!("--links: expected 1 to {MAX_ROWS} numbers of links");
    }
    let (robot, wave, own_fitting, own) = body_wave(args, registry)?;
    let fitting = match args.fitting {
        Some(FittingArg::RigidBody) => Fitting::RigidBody,
        Some(FittingArg::Curve) => Fitting::Curve,
        None => own_fitting,
    };
    let (error, said) = match args.error {
        ErrorArg::Square => (LinkError::Square, "mean square error (paper 000, eq. 9)"),
        ErrorArg::Linear => (LinkError::Linear, "mean magnitude of the linear error (paper 000, eq. 8)"),
    };
    let method = match fitting {
        Fitting::RigidBody => "rigid-body fitting",
        Fitting::Curve => "curve fitting",
    };
    let (order, ordered) = if args.decreasing {
        (LinkOrder::Decreasing, ", each link no longer than the one ahead")
    } else {
        (LinkOrder::Free, "")
    };
    let span: f64 = own.iter().sum();
    let mut lines = vec![
        format!(
            "{robot}: body wave c1 = {}, c2 = {}, wavelength {} m, over its {span:.4} m span; each row's lengths minimise \
             the {said} of {method} over one period ({} instants){ordered}",
            wave.c1,
            wave.c2,
            wave.wavelength,
            nekton_core::gait::link_lengths::SAMPLES
        ),
        String::new(),
        format!("{:<6} {:<22} {:<28} {:>22} {:>23}", "", "", "", "linear error, m^2", "square error, m^3"),
        format!(
            "{:<6} {:<22} {:<28} {:>10} {:>11} {:>11} {:>11}",
            "links", "link-length ratio", "lengths, m", "curve", "rigid body", "curve", "rigid body"
        ),
    ];
    for &n in &args.links {
        let best =
            optimise_lengths(&wave, span, n, order, (fitting, error)).map_err(|e| anyhow!("--links {n}: {e}"))?;
        lines.push(row(&n.to_string(), &best.lengths, &wave));
    }
    lines.push(String::new());
    lines.push(row("own", &own, &wave));
    lines.push(format!("(`own`: the robot's {} links as the scene lays them out)", own.len()));
    Ok(lines)
}

/// `nekton optimise-links`.
pub(crate) fn command(args: &LinksArgs, registry: &Registry) -> Result<(), CliError> {
    let lines = optimise(args, registry)?;
    for line in lines {
        out!("{line}");
    }
    Ok(())
}
