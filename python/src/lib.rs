//! `nekton_sim._native`: Nekton's engine handle ([`nekton_run::Simulation`]) for Python. The
//! Python package (`py/nekton_sim/`) wraps it; this module turns the handle's typed errors into
//! Python exceptions and its reads into fresh numpy arrays.

mod batch;
mod engine;
mod errors;
mod noise;

use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;

/// The repository's scenes the package's environments run, built into the module (so that an
/// installed package has them, and they are the repository's own, never a copy).
const SHIPPED: [(&str, &str); 2] = [
    ("scenes/p000_three_link_fish.ron", include_str!("../../scenes/p000_three_link_fish.ron")),
    ("scenes/p004_sealion.ron", include_str!("../../scenes/p004_sealion.ron")),
];

/// The text of a shipped scene, by its path in the repository (`scenes/p000_three_link_fish.ron`).
#[pyfunction]
fn shipped_scene(path: &str) -> PyResult<&'static str> {
    SHIPPED.iter().find(|(p, _)| *p == path).map(|(_, text)| *text).ok_or_else(|| {
        let known: Vec<&str> = SHIPPED.iter().map(|(p, _)| *p).collect();
        PyKeyError::new_err(format!("no shipped scene {path}; there are {}", known.join(", ")))
    })
}

/// Panics, on purpose: the test that a panic in Rust reaches Python as an exception (pyo3's
/// `PanicException`) and never takes the interpreter down. No input of the package's own calls
/// is known to panic.
#[pyfunction]
fn _panic_for_tests() {
    panic!("a panic raised on purpose by nekton_sim._native._panic_for_tests");
}

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<engine::Engine>()?;
    m.add_class::<batch::Batch>()?;
    m.add_function(wrap_pyfunction!(shipped_scene, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_tests, m)?)?;
    m.add("SceneError", m.py().get_type::<errors::SceneError>())?;
    m.add("DivergenceError", m.py().get_type::<errors::DivergenceError>())?;
    m.add("ENGINE_VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
