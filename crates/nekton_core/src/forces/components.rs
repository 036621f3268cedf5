//! The built-in force models' components, on the links they act on.

use bevy_ecs::prelude::Component;
use glam::DVec3;
use nekton_hydro::drag::{DragStrip, QuadraticDrag, SlenderDrag};
use nekton_hydro::{AddedMassForm, AddedMassMatrices};

/// Buoyancy: displaced volume and the centre of buoyancy relative to the centre of mass.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Buoyancy {
    /// Displaced volume, m^3.
    pub volume: f64,
    /// Centre of buoyancy relative to the centre of mass, body frame, m.
    pub centre_offset: DVec3,
}

/// One drag law (`docs/physics.md` section 1).
#[derive(Clone, Debug, PartialEq)]
pub enum DragLaw {
    /// Per-axis quadratic drag (also paper 003's lumped form).
    Quadratic(QuadraticDrag),
    /// Kelasidi's slender-link drag.
    Slender(SlenderDrag),
    /// Drag by strips.
    Strips(Vec<DragStrip>),
    /// Stokes drag of a sphere of this radius, m.
    Stokes(f64),
}

/// Drag on a link: its laws, summed, and whether the linearised implicit factor is on.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Drag {
    /// The laws acting on the link.
    pub laws: Vec<DragLaw>,
    /// Mass on each body axis including added mass, kg, for the implicit factor.
    pub effective_mass: DVec3,
    /// Apply `F / (1 + 2 k |v| dt / m_eff)` per axis to the quadratic and slender laws.
    pub implicit: bool,
}

/// Added mass of a link (`docs/physics.md` section 2). The isotropic part `m_iso` and the diagonal
/// added inertia are in the link's rapier mass properties; the velocity terms of the anisotropic
/// rest `dM = M11 - m_iso I` (including the Munk moment) are applied explicitly in the Hydro set,
/// and its acceleration term implicitly by the bridge after rapier's step.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct AddedMass {
    /// The full diagonal matrices, body frame.
    pub matrices: AddedMassMatrices,
    /// How they were obtained (method and basis).
    pub basis: String,
    /// How the added mass acts (Kirchhoff's equations, or the acceleration form).
    pub form: AddedMassForm,
}

/// Marks the link of a free body (a single-link robot) whose whole added-mass force, Munk moment
/// included, the bridge steps by the implicit midpoint rule (`docs/physics.md` section 2.10): the
/// Hydro set adds no Munk moment to it.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct KirchhoffStepped;

/// Lighthill's trailing-edge force on the link that ends the body (`docs/physics.md` section 4):
/// `F_TE = -m w u n + 1/2 m w^2 t` at the tip, `t` the link's x axis (head-ward), `n` its y axis.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct TrailingEdge {
    /// Lateral added mass per unit length at the trailing edge, kg/m.
    pub added_mass_per_length: f64,
    /// The tip in the link's frame, m.
    pub tip: DVec3,
}

/// A blade-element fin on a link (`docs/physics.md` section 3).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Fin(pub nekton_hydro::fin::BladeFin);

/// MuJoCo's ellipsoid fluid model on a link (`docs/physics.md` section 6).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct EllipsoidFluidModel(pub nekton_hydro::mujoco_fluid::EllipsoidFluid);

/// A prescribed external load (world frame, at the centre of mass) acting on a link between two
/// times: for experiments and closed-form checks.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct AppliedLoad {
    /// Loads on this link: (force N, torque N m, start s, end s).
    pub loads: Vec<(DVec3, DVec3, f64, f64)>,
}
