//! Step cost of N four-link swimmers (N = 1, 10, 100) with drag, buoyancy and added mass, against
//! the same bodies and joints stepped by bare rapier, in one bench run (compare the ratios); and
//! one long chain of 10 to 100 links, both ways (`*_long`).
//!
//! - `bare_rapier`: four bodies per chain with the same mass properties, three revolute multibody
//!   joints, no forces but rapier's own (gravity off, default joint damping cleared as Nekton does).
//! - `bare_rapier_forces`: the same world stepped by a minimal loop that applies the forces of
//!   `nekton_isotropic` without ECS (issue 13, goal 2's "bare rapier"): every link's velocity
//!   `J qd` read from its multibody as Nekton reads it, weight, buoyancy at its centre, quadratic
//!   drag from `nekton_hydro`, the tail's load, pushed into rapier as one force and torque.
//! - `nekton_isotropic`: the full Nekton step: weight, buoyancy, quadratic drag and isotropic added
//!   mass (spheroids' smallest added mass carried in rapier's mass, the rest turned off).
//! - `nekton_anisotropic`: the same robots with their full ellipsoid added mass: the velocity
//!   terms and the implicit joint-space correction of the anisotropic rest.
//!
//! - `nekton_anisotropic_threads`: 100 of those chains on one pool stepped on 1 and 2 threads
//!   (issue 13, goal 4: the pool split into one rapier world per thread; the same numbers).
//!
//! Run with `cargo bench --bench step`; divan prints the time per step.

#![allow(missing_docs)]

use glam::DVec3;
use nekton::core::Engine;
use nekton::hydro::buoyancy::{buoyancy_wrench, weight_wrench};
use nekton::hydro::drag::QuadraticDrag;
use nekton::hydro::{BodyVelocity, Shape, Wrench};
use nekton::scene::{Registry, SceneSource, load_scene_str};
use rapier3d::prelude::{
    IntegrationParameters, MassProperties, PhysicsWorld, Pose, RevoluteJointBuilder, RigidBodyBuilder, RigidBodyHandle,
};

fn main() {
    divan::main();
}

const COUNTS: [usize; 3] = [1, 10, 100];

/// Link counts of the single long chain (issue 13, goal 5: how the step scales with links).
const LONG: [usize; 4] = [10, 20, 50, 100];

/// Half-lengths of the four links (ellipsoid semi-axes along x), m.
const HALF_LENGTHS: [f64; 4] = [0.06, 0.04, 0.035, 0.025];

/// The links' half-lengths: the four above, or `links` of 0.02 m for a long chain.
fn half_lengths(links: usize) -> Vec<f64> {
    if links == 4 { HALF_LENGTHS.to_vec() } else { vec![0.02; links] }
}

fn scene_text(count: usize, links_per_chain: usize, added_mass: &str) -> String {
    let half = half_lengths(links_per_chain);
    let mut robots = String::new();
    for i in 0..count {
        let (x, y) = ((i % 10) as f64 * 0.5, (i / 10) as f64 * 0.5);
        let mut links = String::new();
        let mut joints = String::new();
        for (k, a) in half.iter().enumerate() {
            let volume = 4.0 / 3.0 * std::f64::consts::PI * a * 0.02 * 0.025;
            links.push_str(&format!(
                "(name: \"l{k}\", shape: Ellipsoid(semi_axes: ({a}, 0.02, 0.025)), mass: {m}, \
                 buoyancy_offset: (0.0, 0.0, 0.002), added_mass: {added_mass}, \
                 drag: [Quadratic(cd: (0.05, 1.0, 1.0))]),",
                m = 1000.0 * volume
            ));
            if k > 0 {
                joints.push_str(&format!(
                    "(name: \"j{k}\", parent: \"l{p}\", child: \"l{k}\", kind: Revolute(axis: (0.0, 0.0, 1.0)), \
                     parent_anchor: ({pa}, 0.0, 0.0), child_anchor: ({a}, 0.0, 0.0)),",
                    p = k - 1,
                    pa = -half[k - 1]
                ));
            }
        }
        let tail = links_per_chain - 1;
        robots.push_str(&format!(
            "(name: \"r{i}\", morphology: \"chain\", pose: (position: ({x}, {y}, 1.0)), \
             loads: [(link: \"l{tail}\", force: (0.0, 0.01, 0.0))], params: (links: [{links}], joints: [{joints}])),"
        ));
    }
    format!("(version: 1, dt: 0.001, duration: 1.0, robots: [{robots}])")
}

fn nekton_engine(count: usize, links: usize, added_mass: &str) -> Engine {
    nekton_engine_on(count, links, added_mass, 1)
}

fn nekton_engine_on(count: usize, links: usize, added_mass: &str, threads: usize) -> Engine {
    let text = scene_text(count, links, added_mass);
    let mut scene = load_scene_str(SceneSource::new("bench", text), &Registry::with_builtins()).expect("valid");
    scene.settings.threads = threads;
    let mut engine = scene.build_engine().expect("builds");
    for _ in 0..100 {
        engine.step().expect("no divergence");
    }
    engine
}

fn bare_world(count: usize, links: usize) -> PhysicsWorld {
    bare_world_with_handles(count, links).0
}

/// The bare world, with every link's body handle and half-length in spawn order.
fn bare_world_with_handles(count: usize, links: usize) -> (PhysicsWorld, Vec<(RigidBodyHandle, f64)>) {
    let half = half_lengths(links);
    let mut handles = Vec::new();
    let mut world = PhysicsWorld::new();
    world.gravity = glam::Vec3::ZERO;
    world.integration_parameters = IntegrationParameters { dt: 0.001, num_solver_iterations: 1, ..Default::default() };
    for i in 0..count {
        let (x, y) = ((i % 10) as f32 * 0.5, (i / 10) as f32 * 0.5);
        let mut previous: Option<(rapier3d::prelude::RigidBodyHandle, f32)> = None;
        let mut along = 0.0_f32;
        for (k, &a) in half.iter().enumerate() {
            let a = a as f32;
            if k > 0 {
                along -= half[k - 1] as f32 + a;
            }
            let mass = 1000.0 * 4.0 / 3.0 * std::f32::consts::PI * a * 0.02 * 0.025;
            let props = MassProperties::new(glam::Vec3::ZERO, mass * 1.1, glam::Vec3::new(1e-5, 4e-5, 4e-5));
            let body = RigidBodyBuilder::dynamic()
                .pose(Pose::from_translation(glam::Vec3::new(x + along, y, 1.0)))
                .additional_mass_properties(props)
                .gravity_scale(0.0)
                .can_sleep(false)
                .build();
            let handle = world.insert_body(body);
            handles.push((handle, f64::from(a)));
            if let Some((parent, parent_half)) = previous {
                let joint = RevoluteJointBuilder::new(glam::Vec3::Z)
                    .local_anchor1(glam::Vec3::new(-parent_half, 0.0, 0.0))
                    .local_anchor2(glam::Vec3::new(a, 0.0, 0.0))
                    .contacts_enabled(false);
                world.insert_multibody_joint(parent, handle, joint);
            }
            previous = Some((handle, a));
        }
    }
    for _ in 0..100 {
        world.step();
    }
    (world, handles)
}

/// Water density, kg/m^3, and gravity, m/s^2, as the scene's defaults.
const RHO: f64 = 1000.0;
const G: f64 = 9.81;

/// One link's forces, as `scene_text` gives them: its mass (neutral), its displaced volume with
/// the centre of buoyancy 2 mm above the centre of mass, quadratic drag with `C_D = (0.05, 1, 1)`
/// on the ellipsoid's projected areas, and the tail's 0.01 N sideways load.
struct BareLink {
    handle: RigidBodyHandle,
    mass: f64,
    volume: f64,
    drag: QuadraticDrag,
    load: DVec3,
}

fn bare_links(handles: &[(RigidBodyHandle, f64)], links_per_chain: usize) -> Vec<BareLink> {
    handles
        .iter()
        .enumerate()
        .map(|(i, &(handle, a))| {
            let shape = Shape::Ellipsoid { semi_axes: DVec3::new(a, 0.02, 0.025) };
            let volume = 4.0 / 3.0 * std::f64::consts::PI * a * 0.02 * 0.025;
            let tail = i % links_per_chain == links_per_chain - 1;
            BareLink {
                handle,
                mass: RHO * volume,
                volume,
                drag: QuadraticDrag::from_coefficients(RHO, DVec3::new(0.05, 1.0, 1.0), shape.projected_areas()),
                load: if tail { DVec3::new(0.0, 0.01, 0.0) } else { DVec3::ZERO },
            }
        })
        .collect()
}

/// One step of the minimal loop: every link's wrench from its start-of-step state, then rapier.
fn bare_forces_step(world: &mut PhysicsWorld, links: &[BareLink]) {
    for link in links {
        let rb = &world.bodies[link.handle];
        let rotation = rb.rotation().as_dquat().normalize();
        let mb_link = world.multibody_joints.rigid_body_link(link.handle).expect("a chain link");
        let multibody = world.multibody_joints.get_multibody(mb_link.multibody).expect("its multibody");
        let (j, qd) = (multibody.body_jacobian(mb_link.id), multibody.generalized_velocity());
        let row = |r: usize| (0..qd.len()).map(|c| j[(r, c)] * qd[c]).sum::<f32>();
        let linear = DVec3::new(f64::from(row(0)), f64::from(row(1)), f64::from(row(2)));
        let angular = DVec3::new(f64::from(row(3)), f64::from(row(4)), f64::from(row(5)));
        let v = BodyVelocity::relative_to_water(rotation, linear, angular, DVec3::ZERO);
        let mut wrench = weight_wrench(link.mass, G);
        wrench += buoyancy_wrench(RHO, link.volume, G, rotation, DVec3::new(0.0, 0.0, 0.002));
        wrench += link.drag.wrench(&v).rotated(rotation);
        wrench += Wrench::new(link.load, DVec3::ZERO);
        let rb = world.bodies.get_mut(link.handle).expect("the link's body");
        rb.reset_forces(false);
        rb.reset_torques(false);
        rb.add_force(wrench.force.as_vec3(), false);
        rb.add_torque(wrench.torque.as_vec3(), false);
    }
    world.step();
}

#[divan::bench(args = COUNTS)]
fn bare_rapier(bencher: divan::Bencher, count: usize) {
    let mut world = bare_world(count, 4);
    bencher.counter(divan::counter::ItemsCount::new(4 * count)).bench_local(|| world.step());
}

#[divan::bench(args = COUNTS)]
fn bare_rapier_forces(bencher: divan::Bencher, count: usize) {
    let (mut world, handles) = bare_world_with_handles(count, 4);
    let links = bare_links(&handles, 4);
    bencher.counter(divan::counter::ItemsCount::new(4 * count)).bench_local(|| bare_forces_step(&mut world, &links));
}

#[divan::bench(args = LONG)]
fn bare_rapier_long(bencher: divan::Bencher, links: usize) {
    let mut world = bare_world(1, links);
    bencher.counter(divan::counter::ItemsCount::new(links)).bench_local(|| world.step());
}

#[divan::bench(args = LONG)]
fn nekton_anisotropic_long(bencher: divan::Bencher, links: usize) {
    let mut engine = nekton_engine(1, links, "Auto");
    bencher.counter(divan::counter::ItemsCount::new(links)).bench_local(|| engine.step().expect("steps"));
}

#[divan::bench(args = COUNTS)]
fn nekton_isotropic(bencher: divan::Bencher, count: usize) {
    // The smallest entry of each spheroid's M11, as an explicit isotropic added mass.
    let mut engine = nekton_engine(count, 4, "Explicit(translational: (0.003, 0.003, 0.003))");
    bencher.counter(divan::counter::ItemsCount::new(4 * count)).bench_local(|| engine.step().expect("steps"));
}

#[divan::bench(args = COUNTS)]
fn nekton_anisotropic(bencher: divan::Bencher, count: usize) {
    let mut engine = nekton_engine(count, 4, "Auto");
    bencher.counter(divan::counter::ItemsCount::new(4 * count)).bench_local(|| engine.step().expect("steps"));
}

#[divan::bench(args = [1, 2])]
fn nekton_anisotropic_threads(bencher: divan::Bencher, threads: usize) {
    let mut engine = nekton_engine_on(100, 4, "Auto", threads);
    bencher.counter(divan::counter::ItemsCount::new(400_usize)).bench_local(|| engine.step().expect("steps"));
}

#[divan::bench(args = [1, 2])]
fn nekton_isotropic_threads(bencher: divan::Bencher, threads: usize) {
    let mut engine = nekton_engine_on(100, 4, "Explicit(translational: (0.003, 0.003, 0.003))", threads);
    bencher.counter(divan::counter::ItemsCount::new(400_usize)).bench_local(|| engine.step().expect("steps"));
}
