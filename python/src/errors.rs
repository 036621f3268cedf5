//! The handle's errors as Python exceptions: a scene's (or an override's) as `SceneError` with the
//! located message the command line prints, a divergence as `DivergenceError` naming robot, link,
//! step and time, a bad argument as `ValueError` (or `KeyError` for a name that is not there).

use nekton_run::SimulationError;
use pyo3::PyErr;
use pyo3::exceptions::{PyKeyError, PyRuntimeError, PyValueError};

pyo3::create_exception!(
    nekton_sim,
    SceneError,
    PyValueError,
    "A scene or an override that cannot be used: the message names file:line:col and the field."
);
pyo3::create_exception!(
    nekton_sim,
    DivergenceError,
    PyRuntimeError,
    "The run diverged: the message names the robot, the link, the step and the time. Reset to go on."
);

/// The Python exception of a handle's error.
pub(crate) fn to_python(error: SimulationError) -> PyErr {
    let message = error.to_string();
    match error {
        SimulationError::Scene(_) => SceneError::new_err(message),
        SimulationError::Diverged(_) => DivergenceError::new_err(message),
        SimulationError::Unknown { .. } => PyKeyError::new_err(message),
        _ => PyValueError::new_err(message),
    }
}
