//! Added mass (`docs/physics.md` section 2): the part of it that is a force in the Hydro set (the
//! Munk moment, the acceleration form's difference, the whole Kirchhoff force on a prescribed
//! link). The rest is not a force on a link: the isotropic part is in rapier's mass properties and
//! the anisotropic rest is applied implicitly in joint space by the bridge
//! (`bridge/added_mass/`), which records what it applied in this model's entry. On a link whose
//! spec gives added mass.

use super::super::builtin::{Builtin, LinkInput};
use super::body_velocity;
use crate::components::LinkState;
use crate::control::Retractable;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench, Parameter};
use crate::prescribed::PrescribedLink;
use crate::water::Water;
use bevy_ecs::prelude::{Component, EntityWorldMut, Has, Query, Res};
use bevy_ecs::world::EntityRef;
use glam::DVec3;
use nekton_hydro::acceleration_form::acceleration_form_change;
use nekton_hydro::added_mass::kirchhoff_wrench;
use nekton_hydro::{AddedMassForm, AddedMassMatrices, Wrench};

/// The model's name in the table.
pub(crate) const NAME: &str = "added_mass";

/// The model.
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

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

fn info() -> ForceModelInfo {
    ForceModelInfo::new(
        NAME,
        [170, 90, 230],
        true,
        "Kirchhoff's added-mass force: the anisotropic rest implicit in joint space in impulse form, the Munk moment explicit",
    )
    .with_parameter_reader(added_mass_application)
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<AddedMass, _>(compute_added_mass);
}

/// A link with added mass carries it (with its retracted matrices, for a deploying fin).
fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    let link = input.spec;
    let form = match link.added_mass_form {
        AddedMassForm::Kirchhoff => "",
        AddedMassForm::Acceleration => "; acting in the acceleration form (no Munk moment)",
    };
    if let Some((retracted, retracted_basis)) = &link.retracted_added_mass {
        let basis = format!("deployed: {}; retracted: {retracted_basis}{form}", link.added_mass_basis);
        entity.insert((
            AddedMass { matrices: link.added_mass, basis, form: link.added_mass_form },
            Retractable { retracted: *retracted, deployed: link.added_mass },
        ));
        true
    } else if link.added_mass != AddedMassMatrices::ZERO {
        entity.insert(AddedMass {
            matrices: link.added_mass,
            basis: format!("{}{form}", link.added_mass_basis),
            form: link.added_mass_form,
        });
        true
    } else {
        false
    }
}

/// What the added-mass system reads of a link: its matrices and state, its wrench, whether its
/// motion is prescribed and whether the bridge steps its whole Kirchhoff force.
type AddedMassLink = (
    &'static AddedMass,
    &'static LinkState,
    &'static mut LinkWrench,
    Option<&'static PrescribedLink>,
    Has<KirchhoffStepped>,
);

/// Added mass (`docs/physics.md` section 2.8). On a link whose motion is prescribed, the whole
/// Kirchhoff force from the known motion. Otherwise the isotropic part and the rotational added
/// inertia are in rapier's mass properties, and the rest (the anisotropic `dM = M11 - m_iso I` and
/// the coupling `M12`) carries the fluid impulse `P = dM v_b + M12 w_b` (body frame), whose force
/// and moment `-dP/dt`, `-dL/dt` the bridge applies implicitly in impulse form; what is left is
/// Kirchhoff's moment `-v_b x P` (the Munk moment, which turns a slender body broadside),
/// explicit, at the start-of-step state, except on a free body, which the bridge steps whole
/// ([`KirchhoffStepped`]). A link in the acceleration form (`docs/physics.md` section 2.12) gets
/// the difference of that form from Kirchhoff's instead, which has no Munk moment.
fn compute_added_mass(water: Res<Water>, mut links: Query<AddedMassLink>) {
    for (added, state, mut wrench, prescribed, stepped) in &mut links {
        let v = body_velocity(state, &water);
        let rotation = state.rotation_f64();
        if prescribed.is_some() {
            // A link whose motion is prescribed is outside the dynamics: its whole Kirchhoff
            // force, acceleration terms included, is computed from its known motion.
            let acceleration = rotation.conjugate() * state.linear_acceleration.as_dvec3() - v.angular.cross(v.linear);
            let angular_acceleration = rotation.conjugate() * state.angular_acceleration.as_dvec3();
            let mut w = kirchhoff_wrench(&added.matrices, v.linear, v.angular, acceleration, angular_acceleration);
            if added.form == AddedMassForm::Acceleration {
                let (force, moment) = acceleration_form_change(&added.matrices, v.linear, v.angular);
                w = Wrench::new(w.force + force, w.torque + moment);
            }
            wrench.add(ForceModelId::ADDED_MASS, w.rotated(rotation));
            continue;
        }
        let rest = added.matrices.rest();
        if stepped || rest == AddedMassMatrices::ZERO {
            continue;
        }
        let (impulse, _) = rest.impulse(v.linear, v.angular);
        let munk = -v.linear.cross(impulse);
        let explicit = match added.form {
            AddedMassForm::Kirchhoff => Wrench::new(DVec3::ZERO, munk),
            AddedMassForm::Acceleration => {
                // The acceleration form: Kirchhoff's less his velocity products, which cancels
                // the Munk moment (docs/physics.md section 2.12).
                let (force, moment) = acceleration_form_change(&rest, v.linear, v.angular);
                Wrench::new(force, munk + moment)
            }
        };
        wrench.add(ForceModelId::ADDED_MASS, explicit.rotated(rotation));
    }
}

/// How the engine applies a link's added mass (its matrices are among the link's mass
/// properties in `inspect`).
fn added_mass_application(entity: &EntityRef<'_>) -> Vec<Parameter> {
    let Some(added) = entity.get::<AddedMass>() else { return Vec::new() };
    let how = if entity.contains::<PrescribedLink>() {
        "the whole Kirchhoff force, from the prescribed motion"
    } else if added.matrices.rest() == nekton_hydro::AddedMassMatrices::ZERO {
        "isotropic: all of it in rapier's mass properties"
    } else {
        "isotropic part in rapier's mass properties, anisotropic rest (and force-moment coupling) implicit in joint space (impulse form), Munk moment explicit"
    };
    vec![Parameter::text("applied as", how)]
}
