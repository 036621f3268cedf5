//! `nekton_sim._native`: Nekton's engine handle ([`nekton_run::Simulation`]) for Python. The
//! Python package (`py/nekton_sim/`) wraps it; this module turns the handle's typed errors into
//! Python exceptions and its reads into fresh numpy arrays.

mod batch;
mod engine;
mod errors;

use pyo3::prelude::*;

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<engine::Engine>()?;
    m.add_class::<batch::Batch>()?;
    m.add("SceneError", m.py().get_type::<errors::SceneError>())?;
    m.add("DivergenceError", m.py().get_type::<errors::DivergenceError>())?;
    m.add("ENGINE_VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
