//! `Batch`: N copies of one scene, stepped together in one call, in parallel on every core with
//! the interpreter released, each copy exactly the engine a single `Engine` of the scene would be
//! (the same code stepping the same state: bit for bit). What vector environments run on.

use crate::engine::link_row;
use crate::errors::to_python;
use crate::noise::perturbation;
use nekton_core::{JointState, LinkState};
use nekton_run::{RobotId, Simulation};
use nekton_scene::{Assignment, SceneSource};
use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray1, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// Most copies in one batch.
const MAX_COPIES: usize = 4096;

/// N copies of one scene.
#[pyclass(module = "nekton_sim")]
pub(crate) struct Batch {
    copies: Vec<Simulation>,
    /// Each copy's divergence message since its last reset (a diverged copy does not step).
    diverged: Vec<Option<String>>,
}

impl Batch {
    fn robot_id(&self, robot: &str) -> PyResult<RobotId> {
        self.copies[0].robot(robot).map_err(to_python)
    }

    fn copy(&self, index: usize) -> PyResult<&Simulation> {
        self.copies
            .get(index)
            .ok_or_else(|| PyValueError::new_err(format!("copy {index}: expected 0 to {}", self.copies.len() - 1)))
    }
}

#[pymethods]
impl Batch {
    /// `Batch(scene, copies, set=None)`: `copies` engines of one scene (a path or a scene's text,
    /// with `set` as `Engine` takes it).
    #[new]
    #[pyo3(signature = (scene, copies, set = None))]
    fn new(scene: &str, copies: usize, set: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        if !(1..=MAX_COPIES).contains(&copies) {
            return Err(PyValueError::new_err(format!("copies: expected 1 to {MAX_COPIES}, got {copies}")));
        }
        let assignments: Vec<Assignment> = crate::engine::assignments(set)?;
        let registry = nekton_shipped::registry();
        let first = if crate::engine::is_text(scene) {
            Simulation::from_source(&SceneSource::new("<text>", scene), &registry, &assignments)
        } else {
            Simulation::load(scene, &registry, &assignments)
        }
        .map_err(to_python)?;
        let scene = first.scene().clone();
        let mut all = vec![first];
        for _ in 1..copies {
            all.push(Simulation::new(scene.clone()).map_err(to_python)?);
        }
        Ok(Self { diverged: vec![None; copies], copies: all })
    }

    /// How many copies.
    fn __len__(&self) -> usize {
        self.copies.len()
    }

    /// The timestep, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.copies[0].dt()
    }

    /// A robot's driven joints, in the order `set_joint_torques` takes its columns.
    fn driven_joints(&self, robot: &str) -> PyResult<Vec<String>> {
        Ok(self.copies[0].robots()[self.robot_id(robot)?.index()].driven.clone())
    }

    /// Advances `n` steps every copy that has not diverged (of those `active` marks, when given),
    /// in parallel, the interpreter released; returns which copies diverged in this call (a bool
    /// array; `divergence(i)` says how).
    #[pyo3(signature = (n = 1, active = None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        n: u64,
        active: Option<PyReadonlyArray1<'py, bool>>,
    ) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let active: Vec<bool> = match active {
            Some(a) => a.as_array().to_vec(),
            None => vec![true; self.copies.len()],
        };
        if active.len() != self.copies.len() {
            return Err(PyValueError::new_err(format!(
                "active: expected {} flags, got {}",
                self.copies.len(),
                active.len()
            )));
        }
        let Self { copies, diverged } = self;
        let now: Vec<Option<String>> = py.detach(|| {
            copies
                .par_iter_mut()
                .zip(diverged.par_iter().zip(active.par_iter()))
                .map(|(sim, (before, &on))| match (before, on) {
                    (None, true) => sim.step(n).err().map(|e| e.to_string()),
                    _ => None,
                })
                .collect()
        });
        let mut fresh = Vec::with_capacity(now.len());
        for (slot, message) in diverged.iter_mut().zip(now) {
            fresh.push(message.is_some());
            if message.is_some() {
                *slot = message;
            }
        }
        Ok(PyArray1::from_vec(py, fresh))
    }

    /// Copy `index`'s divergence since its last reset, if it diverged.
    fn divergence(&self, index: usize) -> PyResult<Option<String>> {
        self.copy(index)?;
        Ok(self.diverged[index].clone())
    }

    /// Resets copy `index` as `Engine.reset` does (seeded, or to the scene's state).
    #[pyo3(signature = (index, seed = None, **noise))]
    fn reset(&mut self, index: usize, seed: Option<u64>, noise: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        self.copy(index)?;
        let perturbation = perturbation(seed, noise)?;
        let sim = &mut self.copies[index];
        match perturbation {
            Some((seed, p)) => sim.reset_perturbed(seed, &p),
            None => sim.reset(),
        }
        .map_err(to_python)?;
        self.diverged[index] = None;
        Ok(())
    }

    /// Every copy's link states of `robot`: an array of (copies, links, 13).
    fn link_states<'py>(&self, py: Python<'py>, robot: &str) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let id = self.robot_id(robot)?;
        let links = self.copies[0].robots()[id.index()].links.len();
        let mut states = vec![LinkState::default(); links];
        let mut rows = Vec::with_capacity(self.copies.len() * links * crate::engine::LINK);
        for sim in &self.copies {
            sim.read_links(id, &mut states).map_err(to_python)?;
            rows.extend(states.iter().flat_map(link_row));
        }
        Ok(Array3::from_shape_vec((self.copies.len(), links, crate::engine::LINK), rows)
            .expect("13 a link")
            .into_pyarray(py))
    }

    /// Every copy's joint states of `robot`: an array of (copies, joints, 3).
    fn joint_states<'py>(&self, py: Python<'py>, robot: &str) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let id = self.robot_id(robot)?;
        let joints = self.copies[0].robots()[id.index()].joints.len();
        let mut states = vec![JointState::default(); joints];
        let mut rows = Vec::with_capacity(self.copies.len() * joints * crate::engine::JOINT);
        for sim in &self.copies {
            sim.read_joints(id, &mut states).map_err(to_python)?;
            rows.extend(states.iter().flat_map(|s| [s.angle, s.rate, s.torque]));
        }
        Ok(Array3::from_shape_vec((self.copies.len(), joints, crate::engine::JOINT), rows)
            .expect("3 a joint")
            .into_pyarray(py))
    }

    /// Holds every copy's driven joints of `robot` at `torques` (copies x driven joints, N m).
    fn set_joint_torques(&mut self, robot: &str, torques: PyReadonlyArray2<'_, f64>) -> PyResult<()> {
        let id = self.robot_id(robot)?;
        let driven = self.copies[0].driven_joints(id).len();
        let torques = torques.as_array();
        if torques.dim() != (self.copies.len(), driven) {
            return Err(PyValueError::new_err(format!(
                "torques: expected shape ({}, {}), got {:?}",
                self.copies.len(),
                driven,
                torques.dim()
            )));
        }
        for (c, sim) in self.copies.iter_mut().enumerate() {
            for j in 0..driven {
                let value = torques[(c, j)];
                if !value.is_finite() {
                    return Err(PyValueError::new_err(format!(
                        "torques[{c}, {j}]: expected a finite number, got {value}"
                    )));
                }
                let joint = sim.driven_joints(id)[j];
                sim.hold_joint_torque(joint, value).map_err(to_python)?;
            }
        }
        Ok(())
    }

    /// Every copy's simulated time, s: an array of (copies,).
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.copies.iter().map(|s| s.time()).collect())
    }
}
