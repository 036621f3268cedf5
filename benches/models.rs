//! The cost of each force model per link (one evaluation of the pure model, as the Hydro set
//! calls it every step for every link that carries it), and the step cost of the mixed pool
//! (scenes/mixed_pool.ron: seven robots, 40 links, contacts on).
//!
//! Run with `cargo bench --bench models`.

#![allow(missing_docs)]

use glam::{DQuat, DVec3};
use nekton::hydro::BodyVelocity;
use nekton::hydro::added_mass::{ellipsoid, kirchhoff_velocity_terms};
use nekton::hydro::buoyancy::buoyancy_wrench;
use nekton::hydro::drag::{DragStrip, QuadraticDrag, SlenderDrag, stokes_wrench, strip_drag_wrench};
use nekton::hydro::fin::{BladeFin, CoefficientLaw, Planform};
use nekton::hydro::mujoco_fluid::EllipsoidFluid;
use nekton::hydro::reactive::trailing_edge_force;
use std::hint::black_box;

fn main() {
    divan::main();
}

fn velocity() -> BodyVelocity {
    BodyVelocity { linear: DVec3::new(0.3, -0.05, 0.02), angular: DVec3::new(0.1, -0.2, 1.5) }
}

#[divan::bench]
fn quadratic_drag() -> nekton::hydro::Wrench {
    let drag = QuadraticDrag::from_coefficients(1000.0, DVec3::new(0.05, 1.0, 1.0), DVec3::new(0.002, 0.01, 0.012));
    black_box(drag).wrench(&black_box(velocity()))
}

#[divan::bench]
fn slender_drag() -> nekton::hydro::Wrench {
    black_box(SlenderDrag::for_link(1000.0, 0.05, 0.01, 0.012, 0.03, 2.0)).wrench(&black_box(velocity()))
}

#[divan::bench]
fn strip_drag_8_strips() -> nekton::hydro::Wrench {
    let strips: Vec<DragStrip> = (0..8)
        .map(|i| DragStrip { centre: DVec3::new(-0.25 + 0.0625 * i as f64, 0.0, 0.0), coefficients: DVec3::splat(2.0) })
        .collect();
    strip_drag_wrench(black_box(&strips), &black_box(velocity()))
}

#[divan::bench]
fn stokes_drag() -> nekton::hydro::Wrench {
    stokes_wrench(1e-3, black_box(0.01), &black_box(velocity()))
}

#[divan::bench]
fn added_mass_velocity_terms(bencher: divan::Bencher) {
    let rest = ellipsoid(1000.0, DVec3::new(0.06, 0.02, 0.03)).rest();
    bencher.bench_local(|| {
        let v = black_box(velocity());
        kirchhoff_velocity_terms(black_box(&rest), v.linear, v.angular)
    });
}

#[divan::bench]
fn buoyancy() -> nekton::hydro::Wrench {
    buoyancy_wrench(
        1000.0,
        black_box(1.5e-4),
        9.81,
        black_box(DQuat::from_rotation_z(0.3)),
        DVec3::new(0.0, 0.0, 0.002),
    )
}

#[divan::bench]
fn blade_fin_10_strips(bencher: divan::Bencher) {
    let fin = BladeFin::new(
        &Planform::Rectangle { span: 0.05, chord: 0.0166 },
        DVec3::new(0.0, -0.025, 0.0),
        DVec3::Y,
        DVec3::X,
        CoefficientLaw::Labriform,
        10,
    );
    bencher.bench_local(|| black_box(&fin).wrench(1000.0, &black_box(velocity())));
}

#[divan::bench]
fn trailing_edge() -> DVec3 {
    trailing_edge_force(black_box(5.03), black_box(DVec3::new(0.3, 0.1, 0.0)), DVec3::X, DVec3::Y)
}

#[divan::bench]
fn mujoco_ellipsoid_fluid(bencher: divan::Bencher) {
    let model = EllipsoidFluid::with_defaults(DVec3::new(0.06, 0.02, 0.03));
    bencher.bench_local(|| black_box(&model).wrench(1000.0, 1e-3, &black_box(velocity())));
}

#[divan::bench(sample_count = 30, sample_size = 10)]
fn mixed_pool_step(bencher: divan::Bencher) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/mixed_pool.ron");
    let scene = nekton::scene::load_scene(path, &nekton::registry()).expect("the shipped scene loads");
    let mut engine = scene.build_engine().expect("builds");
    for _ in 0..500 {
        engine.step().expect("no divergence");
    }
    bencher.counter(divan::counter::ItemsCount::new(40usize)).bench_local(|| engine.step().expect("steps"));
}
