//! Step cost of N four-link swimmers (N = 1, 10, 100) with drag, buoyancy and added mass, against
//! the same bodies and joints stepped by bare rapier, in one bench run (compare the ratios); and
//! one long chain of 10 to 100 links, both ways (`*_long`).
//!
//! - `bare_rapier`: four bodies per chain with the same mass properties, three revolute multibody
//!   joints, no forces but rapier's own (gravity off, default joint damping cleared as Nekton does).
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

use nekton::core::Engine;
use nekton::scene::{Registry, SceneSource, load_scene_str};
use rapier3d::prelude::{
    IntegrationParameters, MassProperties, PhysicsWorld, Pose, RevoluteJointBuilder, RigidBodyBuilder,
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
    let half = half_lengths(links);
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
    world
}

#[divan::bench(args = COUNTS)]
fn bare_rapier(bencher: divan::Bencher, count: usize) {
    let mut world = bare_world(count, 4);
    bencher.counter(divan::counter::ItemsCount::new(4 * count)).bench_local(|| world.step());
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
