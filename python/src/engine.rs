//! `Engine`: one scene's engine, stepped with the interpreter released, read into fresh numpy
//! arrays, steered between steps. Its layout of the arrays:
//!
//! - a link's state, 13 numbers: position x, y, z (m), orientation qw, qx, qy, qz (body to world),
//!   velocity vx, vy, vz (m/s) and angular velocity wx, wy, wz (rad/s), world frame;
//! - a joint's state, 3: angle (rad), rate (rad/s), the torque its servo applied (N m);
//! - a wrench, 6: force fx, fy, fz (N) and torque tx, ty, tz (N m), world frame, about the link's
//!   centre of mass, one per link and force model (`force_models` gives their order).

use crate::errors::to_python;
use crate::noise::perturbation;
use glam::DVec3;
use nekton_core::hydro::Wrench;
use nekton_core::{GaitParameter, JointState, LinkState, RobotSummary};
use nekton_run::{RobotId, Simulation};
use nekton_scene::{Assignment, SceneSource};
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray2, PyArray3, PyReadonlyArray1};
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Numbers in a link's state.
pub(crate) const LINK: usize = 13;
/// Numbers in a joint's state.
pub(crate) const JOINT: usize = 3;

/// A scene's engine.
#[pyclass(module = "nekton_sim")]
pub(crate) struct Engine {
    sim: Simulation,
    /// The scene's name in messages (its path, or `<text>`).
    name: String,
}

/// A link's 13 numbers.
pub(crate) fn link_row(s: &LinkState) -> [f64; LINK] {
    let q = s.rotation_f64();
    let (p, v, w) = (s.position_f64(), s.linear_velocity.as_dvec3(), s.angular_velocity.as_dvec3());
    [p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, w.x, w.y, w.z]
}

/// `set`'s paths and values as assignments (a value that is not a string written as Python
/// prints it).
pub(crate) fn assignments(set: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<Assignment>> {
    let mut out = Vec::new();
    for (path, value) in set.into_iter().flat_map(|s| s.iter()) {
        let path: String = path.extract().map_err(|_| PyValueError::new_err("set: the paths are strings"))?;
        let value: String = match value.extract::<String>() {
            Ok(text) => text,
            Err(_) => value.str()?.to_string(),
        };
        out.push(Assignment { path, value });
    }
    Ok(out)
}

/// Whether `scene` is a scene's text (it starts with `(` or holds a line break), not a path.
pub(crate) fn is_text(scene: &str) -> bool {
    scene.trim_start().starts_with('(') || scene.contains('\n')
}

/// Three numbers as a vector, each finite.
fn vector(what: &str, v: [f64; 3]) -> PyResult<DVec3> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(PyValueError::new_err(format!("{what}[{i}]: expected a finite number, got {}", v[i]))),
        None => Ok(DVec3::from_array(v)),
    }
}

impl Engine {
    fn robot_id(&self, robot: &str) -> PyResult<RobotId> {
        self.sim.robot(robot).map_err(to_python)
    }

    /// One value per driven joint of `robot`, each finite.
    fn per_joint(&self, robot: RobotId, what: &str, values: &[f64]) -> PyResult<()> {
        let joints = self.sim.robots()[robot.index()].driven.len();
        if values.len() != joints {
            return Err(PyValueError::new_err(format!(
                "{what}: expected {joints} values (one per driven joint of robot `{}`), got {}",
                self.sim.robots()[robot.index()].name,
                values.len()
            )));
        }
        match values.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(PyValueError::new_err(format!("{what}[{i}]: expected a finite number, got {}", values[i]))),
            None => Ok(()),
        }
    }
}

#[pymethods]
impl Engine {
    /// `Engine(scene, set=None, name=None)`: `scene` is a scene file's path, or a scene's text (it
    /// starts with `(` or holds a line break; `name` is what its messages call it, `<text>` if
    /// not given); `set` maps paths to values as `nekton run --set` does
    /// (`{"robots[fish000].gait.frequency": 1.5}`; a value that is not a string is written as
    /// Python prints it). Raises `SceneError` with the located message.
    #[new]
    #[pyo3(signature = (scene, set = None, name = None))]
    fn new(scene: &str, set: Option<&Bound<'_, PyDict>>, name: Option<&str>) -> PyResult<Self> {
        let assignments = assignments(set)?;
        let registry = nekton_shipped::registry();
        let (sim, name) = if is_text(scene) {
            let name = name.unwrap_or("<text>").to_owned();
            (Simulation::from_source(&SceneSource::new(&name, scene), &registry, &assignments), name)
        } else {
            (Simulation::load(scene, &registry, &assignments), scene.to_owned())
        };
        Ok(Self { sim: sim.map_err(to_python)?, name })
    }

    fn __repr__(&self) -> String {
        let robots: Vec<&str> = self.sim.robots().iter().map(|r| r.name.as_str()).collect();
        format!("Engine({:?}, robots={robots:?}, t={} s)", self.name, self.sim.time())
    }

    /// Advances `n` steps, the interpreter released meanwhile. Raises `DivergenceError` naming
    /// robot, link, step and time (the state read afterwards is that step's; `reset` to go on).
    #[pyo3(signature = (n = 1))]
    fn step(&mut self, py: Python<'_>, n: u64) -> PyResult<()> {
        let sim = &mut self.sim;
        py.detach(|| sim.step(n)).map_err(to_python)
    }

    /// Back to the scene's initial state (held targets, torques and loads, and gait changes, go
    /// with it). With a `seed`, every free or planar robot's state moves by uniform draws of at
    /// most `position` m, `angle` rad and `velocity` m/s per component, and its revolute joints by
    /// `joint_angle` rad and `joint_rate` rad/s, a planar robot's turn by `turn_rate` rad/s
    /// (`nekton_run::Perturbation`); the same seed gives the same state bit for bit.
    #[pyo3(signature = (seed = None, **noise))]
    fn reset(&mut self, seed: Option<u64>, noise: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        match perturbation(seed, noise)? {
            Some((seed, p)) => self.sim.reset_perturbed(seed, &p),
            None => self.sim.reset(),
        }
        .map_err(to_python)
    }

    /// Simulated time, s.
    #[getter]
    fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Steps taken since the start or the last reset.
    #[getter]
    fn steps(&self) -> u64 {
        self.sim.steps()
    }

    /// The timestep, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.sim.dt()
    }

    /// The scene's duration, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.sim.scene().duration
    }

    /// The robots, in scene order (the rows of `root_states`).
    #[getter]
    fn robots(&self) -> Vec<String> {
        self.sim.robots().iter().map(|r| r.name.clone()).collect()
    }

    /// The force models, in the order of a wrench array's second axis.
    #[getter]
    fn force_models(&self) -> Vec<String> {
        self.sim.force_model_names().map(str::to_owned).collect()
    }

    /// A robot's links (the root first), in the order of its link arrays.
    fn links(&self, robot: &str) -> PyResult<Vec<String>> {
        Ok(self.sim.robots()[self.robot_id(robot)?.index()].links.clone())
    }

    /// A robot's joints, in the order of its joint arrays.
    fn joints(&self, robot: &str) -> PyResult<Vec<String>> {
        Ok(self.sim.robots()[self.robot_id(robot)?.index()].joints.clone())
    }

    /// Every robot's root link state: an array of (robots, 13).
    fn root_states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mut states = vec![LinkState::default(); self.sim.robots().len()];
        self.sim.read_roots(&mut states).map_err(to_python)?;
        let rows: Vec<f64> = states.iter().flat_map(link_row).collect();
        Ok(Array2::from_shape_vec((states.len(), LINK), rows).expect("13 a row").into_pyarray(py))
    }

    /// A robot's dry mass (its links' masses, no added mass), kg.
    fn dry_mass(&self, robot: &str) -> PyResult<f64> {
        Ok(self.sim.robots()[self.robot_id(robot)?.index()].dry_mass)
    }

    /// A robot's rest length along its root's x axis, fins included, m.
    fn body_length(&self, robot: &str) -> PyResult<f64> {
        Ok(self.sim.robots()[self.robot_id(robot)?.index()].body_length)
    }

    /// A robot's driven joints (those with a servo), in the order `set_joint_targets` and
    /// `set_joint_torques` take their values.
    fn driven_joints(&self, robot: &str) -> PyResult<Vec<String>> {
        Ok(self.sim.robots()[self.robot_id(robot)?.index()].driven.clone())
    }

    /// One robot's link states: an array of (links, 13).
    fn link_states<'py>(&self, py: Python<'py>, robot: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let id = self.robot_id(robot)?;
        let mut states = vec![LinkState::default(); self.sim.robots()[id.index()].links.len()];
        self.sim.read_links(id, &mut states).map_err(to_python)?;
        let rows: Vec<f64> = states.iter().flat_map(link_row).collect();
        Ok(Array2::from_shape_vec((states.len(), LINK), rows).expect("13 a row").into_pyarray(py))
    }

    /// One robot's joint states: an array of (joints, 3): angle, rate, torque.
    fn joint_states<'py>(&self, py: Python<'py>, robot: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let id = self.robot_id(robot)?;
        let mut states = vec![JointState::default(); self.sim.robots()[id.index()].joints.len()];
        self.sim.read_joints(id, &mut states).map_err(to_python)?;
        let rows: Vec<f64> = states.iter().flat_map(|s| [s.angle, s.rate, s.torque]).collect();
        Ok(Array2::from_shape_vec((states.len(), JOINT), rows).expect("3 a row").into_pyarray(py))
    }

    /// One robot's wrenches of the last step by force model: an array of (links, models, 6).
    fn wrenches<'py>(&self, py: Python<'py>, robot: &str) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let id = self.robot_id(robot)?;
        let (links, models) = (self.sim.robots()[id.index()].links.len(), self.sim.force_models().len());
        let mut wrenches = vec![Wrench::ZERO; links * models];
        self.sim.read_wrenches(id, &mut wrenches).map_err(to_python)?;
        let rows: Vec<f64> =
            wrenches.iter().flat_map(|w| [w.force.to_array(), w.torque.to_array()]).flatten().collect();
        Ok(Array3::from_shape_vec((links, models, 6), rows).expect("6 a wrench").into_pyarray(py))
    }

    /// One robot's summary so far, as `nekton run` prints it: `U` (m/s), `BL_per_s`, `St`,
    /// `A_over_L`, `Re`, `stride_length`, `P_plus` (W), `E_plus_per_m` (J/m), `COT`, `distance`
    /// (m), `cycles`, `tow_force` (N); `None` where the metric has no value.
    fn summary<'py>(&self, py: Python<'py>, robot: &str) -> PyResult<Bound<'py, PyDict>> {
        let mut s = RobotSummary::default();
        self.sim.read_summary(self.robot_id(robot)?, &mut s);
        let d = PyDict::new(py);
        d.set_item("U", s.forward_speed)?;
        d.set_item("BL_per_s", s.body_lengths_per_second)?;
        d.set_item("St", s.strouhal)?;
        d.set_item("A_over_L", s.amplitude_ratio)?;
        d.set_item("Re", s.reynolds)?;
        d.set_item("stride_length", s.stride_length)?;
        d.set_item("P_plus", s.mean_positive_power)?;
        d.set_item("E_plus_per_m", s.energy_per_metre)?;
        d.set_item("COT", s.cost_of_transport)?;
        d.set_item("distance", s.distance)?;
        d.set_item("cycles", s.cycles)?;
        d.set_item("tow_force", s.tow_force)?;
        Ok(d)
    }

    /// Holds every driven joint of `robot` at target `angles` (rad; one per joint of
    /// `driven_joints`) and `rates` (rad/s, zero if not given) from the next step on, in place of
    /// the gait's, until `release_joints` or a reset.
    #[pyo3(signature = (robot, angles, rates = None))]
    fn set_joint_targets(
        &mut self,
        robot: &str,
        angles: PyReadonlyArray1<'_, f64>,
        rates: Option<PyReadonlyArray1<'_, f64>>,
    ) -> PyResult<()> {
        let id = self.robot_id(robot)?;
        let angles = angles.as_slice()?.to_vec();
        self.per_joint(id, "angles", &angles)?;
        let rates = match rates {
            Some(r) => r.as_slice()?.to_vec(),
            None => vec![0.0; angles.len()],
        };
        self.per_joint(id, "rates", &rates)?;
        for (k, (angle, rate)) in angles.into_iter().zip(rates).enumerate() {
            let joint = self.sim.driven_joints(id)[k];
            self.sim.hold_joint_target(joint, angle, rate).map_err(to_python)?;
        }
        Ok(())
    }

    /// Holds every driven joint of `robot` at feed-forward `torques` (N m; one per joint of
    /// `driven_joints`) from the next step on: on a servo of no stiffness and damping, the joint's torque, clamped at its
    /// `max_torque` (a motor, as Gymnasium's swimmer has).
    fn set_joint_torques(&mut self, robot: &str, torques: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let id = self.robot_id(robot)?;
        let torques = torques.as_slice()?.to_vec();
        self.per_joint(id, "torques", &torques)?;
        for (k, torque) in torques.into_iter().enumerate() {
            let joint = self.sim.driven_joints(id)[k];
            self.sim.hold_joint_torque(joint, torque).map_err(to_python)?;
        }
        Ok(())
    }

    /// Gives every driven joint of `robot` back to its gait and controller.
    fn release_joints(&mut self, robot: &str) -> PyResult<()> {
        let id = self.robot_id(robot)?;
        for k in 0..self.sim.driven_joints(id).len() {
            let joint = self.sim.driven_joints(id)[k];
            self.sim.release_joint(joint);
        }
        Ok(())
    }

    /// Holds a load on a link (N and N m, world frame, at its centre of mass) from the next step
    /// on, until `release_load` or a reset.
    #[pyo3(signature = (robot, link, force, torque = [0.0, 0.0, 0.0]))]
    fn set_load(&mut self, robot: &str, link: &str, force: [f64; 3], torque: [f64; 3]) -> PyResult<()> {
        let link = self.sim.link(self.robot_id(robot)?, link).map_err(to_python)?;
        self.sim.hold_load(link, vector("force", force)?, vector("torque", torque)?).map_err(to_python)
    }

    /// Takes the held load off a link.
    fn release_load(&mut self, robot: &str, link: &str) -> PyResult<()> {
        let link = self.sim.link(self.robot_id(robot)?, link).map_err(to_python)?;
        self.sim.release_load(link);
        Ok(())
    }

    /// Sets `frequency` (Hz) or `amplitude` (rad; a body wave's, m) of `robot`'s gait from the next
    /// step on (its phase `2 pi f t` moves at once; the smooth start stays the scene's).
    fn set_gait(&mut self, robot: &str, parameter: &str, value: f64) -> PyResult<()> {
        let parameter = match parameter {
            "frequency" => GaitParameter::Frequency,
            "amplitude" => GaitParameter::Amplitude,
            other => {
                return Err(PyKeyError::new_err(format!(
                    "gait parameter `{other}`: expected `frequency` or `amplitude`"
                )));
            }
        };
        let id = self.robot_id(robot)?;
        self.sim.set_gait(id, parameter, value).map_err(to_python)
    }
}
