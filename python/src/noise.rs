//! A reset's perturbation from Python keyword arguments: `reset(seed=..., position=...,
//! angle=..., velocity=..., joint_angle=..., joint_rate=..., turn_rate=...)`, each a scale of
//! uniform draws (`nekton_run::Perturbation`).

use nekton_run::Perturbation;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The keywords, in `Perturbation`'s order.
const KEYWORDS: [&str; 6] = ["position", "angle", "velocity", "joint_angle", "joint_rate", "turn_rate"];

/// The seed and the perturbation the keywords give (each scale 0 if not given), or `None` for a
/// reset to the scene's state (no seed); an unknown keyword or a value that is not a number
/// raises `TypeError` naming it, a perturbation without a seed `ValueError`.
pub(crate) fn perturbation(
    seed: Option<u64>,
    noise: Option<&Bound<'_, PyDict>>,
) -> PyResult<Option<(u64, Perturbation)>> {
    let mut scales = [0.0; 6];
    if let Some(noise) = noise {
        for (key, value) in noise.iter() {
            let key: String = key.extract()?;
            let Some(i) = KEYWORDS.iter().position(|k| *k == key) else {
                return Err(PyTypeError::new_err(format!(
                    "reset: no keyword `{key}`; the perturbation's are {}",
                    KEYWORDS.join(", ")
                )));
            };
            scales[i] = value
                .extract::<f64>()
                .map_err(|_| PyTypeError::new_err(format!("reset: {key} is a scale, a number (m, rad, m/s, rad/s)")))?;
        }
    }
    let [position, angle, velocity, joint_angle, joint_rate, turn_rate] = scales;
    let perturbation = Perturbation { position, angle, velocity, joint_angle, joint_rate, turn_rate };
    match seed {
        None if perturbation != Perturbation::default() => {
            Err(PyValueError::new_err("reset: a perturbation needs a seed"))
        }
        None => Ok(None),
        Some(seed) => Ok(Some((seed, perturbation))),
    }
}
