//! Systems of the Hydro set: every force model adds its wrench to the link's accumulator.
//!
//! Each system takes the link's state, brings the velocity relative to the water into the body
//! frame, calls the pure model in `nekton_hydro`, rotates the result back into the world frame and
//! adds it. They run chained in a fixed order so that sums are deterministic.

use crate::components::{Link, LinkState};
use crate::control::Deployable;
use crate::forces::{
    AddedMass, AppliedLoad, Buoyancy, Drag, DragLaw, EllipsoidFluidModel, Fin, ForceModelId, KirchhoffStepped,
    LinkWrench, TrailingEdge,
};
use crate::prescribed::PrescribedLink;
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Has, Query, Res};
use glam::DVec3;
use nekton_hydro::acceleration_form::acceleration_form_change;
use nekton_hydro::added_mass::kirchhoff_wrench;
use nekton_hydro::buoyancy::{buoyancy_wrench, weight_wrench};
use nekton_hydro::drag::{implicit_drag_factor, stokes_wrench, strip_drag_wrench};
use nekton_hydro::reactive::trailing_edge_force;
use nekton_hydro::{AddedMassForm, AddedMassMatrices, BodyVelocity, Wrench};

/// The deployment factor of a link (1 when it is not deployable).
fn deployed(deployable: Option<&Deployable>) -> f64 {
    deployable.map_or(1.0, |d| d.factor)
}

pub(crate) fn body_velocity(state: &LinkState, water: &Water) -> BodyVelocity {
    BodyVelocity::relative_to_water(
        state.rotation_f64(),
        state.linear_velocity.as_dvec3(),
        state.angular_velocity.as_dvec3(),
        water.current,
    )
}

/// Weight `m g` on every link's true mass (rapier's gravity is off: its mass includes added mass).
pub fn compute_weight(water: Res<Water>, mut links: Query<(&Link, &mut LinkWrench)>) {
    for (link, mut wrench) in &mut links {
        wrench.add(ForceModelId::WEIGHT, weight_wrench(link.mass, water.gravity));
    }
}

/// Buoyancy `rho V g` at the centre of buoyancy.
pub fn compute_buoyancy(water: Res<Water>, mut links: Query<(&Buoyancy, &LinkState, &mut LinkWrench)>) {
    for (buoyancy, state, mut wrench) in &mut links {
        let w = buoyancy_wrench(
            water.density,
            buoyancy.volume,
            water.gravity,
            state.rotation_f64(),
            buoyancy.centre_offset,
        );
        wrench.add(ForceModelId::BUOYANCY, w);
    }
}

/// Every drag law of the link, with the implicit factor on the per-axis laws where asked.
pub fn compute_drag(water: Res<Water>, clock: Res<SimClock>, mut links: Query<(&Drag, &LinkState, &mut LinkWrench)>) {
    for (drag, state, mut wrench) in &mut links {
        let v = body_velocity(state, &water);
        let mut body = Wrench::ZERO;
        for law in &drag.laws {
            body += match law {
                DragLaw::Quadratic(q) => {
                    let mut w = q.wrench(&v);
                    if drag.implicit {
                        w.force *= implicit_factors(q.linear, v.linear, clock.dt, drag.effective_mass);
                    }
                    w
                }
                DragLaw::Slender(s) => {
                    let mut w = s.wrench(&v);
                    if drag.implicit {
                        let k = DVec3::new(s.tangential, s.normal.0, s.normal.1);
                        w.force *= implicit_factors(k, v.linear, clock.dt, drag.effective_mass);
                    }
                    w
                }
                DragLaw::Strips(strips) => strip_drag_wrench(strips, &v),
                DragLaw::Stokes(radius) => stokes_wrench(water.viscosity, *radius, &v),
            };
        }
        wrench.add(ForceModelId::DRAG, body.rotated(state.rotation_f64()));
    }
}

fn implicit_factors(k: DVec3, v: DVec3, dt: f64, mass: DVec3) -> DVec3 {
    DVec3::new(
        implicit_drag_factor(k.x, v.x, dt, mass.x),
        implicit_drag_factor(k.y, v.y, dt, mass.y),
        implicit_drag_factor(k.z, v.z, dt, mass.z),
    )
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
pub fn compute_added_mass(water: Res<Water>, mut links: Query<AddedMassLink>) {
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

/// Prescribed loads active at the start of this step (`start <= t < end`).
pub fn compute_applied_loads(clock: Res<SimClock>, mut links: Query<(&AppliedLoad, &mut LinkWrench)>) {
    let t = clock.time();
    for (applied, mut wrench) in &mut links {
        for &(force, torque, start, end) in &applied.loads {
            if t >= start && t < end {
                wrench.add(ForceModelId::APPLIED, Wrench::new(force, torque));
            }
        }
    }
}

/// Lighthill's trailing-edge force at the tip of the link that ends the body, from the tip's
/// velocity relative to the water.
pub fn compute_trailing_edge(
    water: Res<Water>,
    mut links: Query<(&TrailingEdge, &LinkState, &mut LinkWrench, Option<&Deployable>)>,
) {
    for (edge, state, mut wrench, deployable) in &mut links {
        let rotation = state.rotation_f64();
        let offset = rotation * edge.tip;
        let velocity =
            state.linear_velocity.as_dvec3() + state.angular_velocity.as_dvec3().cross(offset) - water.current;
        let force = trailing_edge_force(edge.added_mass_per_length, velocity, rotation * DVec3::X, rotation * DVec3::Y);
        wrench.add(ForceModelId::REACTIVE, Wrench::force_at(force, offset).scaled(deployed(deployable)));
    }
}

/// Every blade-element fin's lift and drag, strip by strip, from the link's velocity relative to
/// the water (its own rotation included).
pub fn compute_fins(water: Res<Water>, mut links: Query<(&Fin, &LinkState, &mut LinkWrench, Option<&Deployable>)>) {
    for (fin, state, mut wrench, deployable) in &mut links {
        let v = body_velocity(state, &water);
        let forces = fin.0.forces(water.density, &v);
        let (rotation, share) = (state.rotation_f64(), deployed(deployable));
        wrench.add(ForceModelId::LIFT, forces.lift.rotated(rotation).scaled(share));
        wrench.add(ForceModelId::FIN_DRAG, forces.drag.rotated(rotation).scaled(share));
    }
}

/// MuJoCo's ellipsoid fluid model (its drag, lifts, viscous terms and added-mass velocity terms).
pub fn compute_ellipsoid_fluid(
    water: Res<Water>,
    mut links: Query<(&EllipsoidFluidModel, &LinkState, &mut LinkWrench)>,
) {
    for (fluid, state, mut wrench) in &mut links {
        let v = body_velocity(state, &water);
        wrench
            .add(ForceModelId::FLUID, fluid.0.wrench(water.density, water.viscosity, &v).rotated(state.rotation_f64()));
    }
}
