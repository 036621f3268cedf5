//! Issue 13, goal 7: a prototype of the first two items of the design for rapier's multibody
//! mass matrix (`docs/performance.md`, section 3), measured on rapier's own data.
//!
//! rapier 0.36's `Multibody::update_mass_matrix` builds, every step and for every multibody, two
//! `n x n` matrices from each link's `6 x n` body Jacobian `J_i` and its `6 x 6` mass matrix
//! `M_i = diag(m_i I, I_i)`: `M = sum_i J_i^T M_i J_i` and `M_acc = sum_i J_i^T (M_i + dt G_i)
//! J_i`, `G_i = [w_i]x I_i - [I_i w_i]x` the gyroscopic derivative on the angular block, with
//! nalgebra's `quadform` over all `n` columns. Its `update_mass_matrix` was 59 % of a 100-chain
//! step with MuJoCo's fluid model (the quadforms alone 25 %). Here the same sums are built from the
//! Jacobians, masses, inertias and angular velocities of a rapier world stepped 100 times, three
//! ways (divan prints the time per build of every multibody's two matrices):
//!
//! - `as_rapier`: two `quadform`s per link over all `n` columns (what rapier does);
//! - `reach`: item 1, the same two `quadform`s on the leading `w x w` block, `w` the degrees of
//!   freedom that move the link (rapier numbers them parent first, so `J_i` is zero past them);
//! - `reach_one_quadform`: items 1 and 2, one `quadform` on the block, and `M_acc` as `M` plus
//!   `dt J_w^T G J_w`, a `3 x w` update per link.
//!
//! Before timing, the setup checks that the three give the same matrices to f32 rounding (a
//! relative 1e-5 of the largest entry). `cargo bench --bench mass_matrix`.

#![allow(missing_docs)]

use rapier3d::na::{DMatrix, Matrix3, Matrix6, Matrix6xX};
use rapier3d::prelude::{
    IntegrationParameters, MassProperties, PhysicsWorld, Pose, RevoluteJointBuilder, RigidBodyBuilder,
};

fn main() {
    divan::main();
}

/// The bench's cases: 100 four-link chains (9 degrees of freedom each), one chain of 50 links.
const CASES: [(usize, usize); 2] = [(100, 4), (1, 50)];

const DT: f32 = 0.001;

/// One link as `update_mass_matrix` sees it.
struct LinkData {
    jacobian: Matrix6xX<f32>,
    mass: f32,
    /// World-frame inertia, kg m^2.
    inertia: Matrix3<f32>,
    /// Angular velocity, world frame, rad/s.
    angvel: rapier3d::na::Vector3<f32>,
    /// Degrees of freedom that move the link (its Jacobian is zero past them).
    reach: usize,
}

/// One multibody: its links and its degrees of freedom.
struct MultibodyData {
    links: Vec<LinkData>,
    ndofs: usize,
}

/// `count` free chains of `links` ellipsoid-sized links joined by revolute joints, turning
/// (a sideways push on each tail), stepped 100 times; every multibody's data read back.
fn rapier_data(count: usize, links: usize) -> Vec<MultibodyData> {
    let mut world = PhysicsWorld::new();
    world.gravity = glam::Vec3::ZERO;
    world.integration_parameters = IntegrationParameters { dt: DT, num_solver_iterations: 1, ..Default::default() };
    let mut roots = Vec::new();
    for i in 0..count {
        let (x, y) = ((i % 10) as f32 * 0.5, (i / 10) as f32 * 0.5);
        let mut previous = None;
        for k in 0..links {
            let a = 0.02_f32;
            let mass = 1000.0 * 4.0 / 3.0 * std::f32::consts::PI * a * 0.02 * 0.025;
            let props = MassProperties::new(glam::Vec3::ZERO, mass, glam::Vec3::new(1e-5, 4e-5, 4e-5));
            let body = RigidBodyBuilder::dynamic()
                .pose(Pose::from_translation(glam::Vec3::new(x - 2.0 * a * k as f32, y, 1.0)))
                .additional_mass_properties(props)
                .angvel(glam::Vec3::new(0.1, 0.2, 0.5 + 0.01 * k as f32))
                .can_sleep(false)
                .build();
            let handle = world.insert_body(body);
            match previous {
                None => roots.push(handle),
                Some(parent) => {
                    let joint = RevoluteJointBuilder::new(glam::Vec3::Z)
                        .local_anchor1(glam::Vec3::new(-a, 0.0, 0.0))
                        .local_anchor2(glam::Vec3::new(a, 0.0, 0.0))
                        .contacts_enabled(false);
                    world.insert_multibody_joint(parent, handle, joint);
                }
            }
            previous = Some(handle);
        }
    }
    for _ in 0..100 {
        world.step();
    }
    roots
        .iter()
        .map(|&root| {
            let link = world.multibody_joints.rigid_body_link(root).expect("a chain's root");
            let mb = world.multibody_joints.get_multibody(link.multibody).expect("its multibody");
            let ndofs = mb.ndofs();
            let links = (0..mb.num_links())
                .map(|id| {
                    let link = mb.link(id).expect("link ids are dense");
                    let rb = &world.bodies[link.rigid_body_handle()];
                    let props = rb.mass_properties().local_mprops;
                    let r = glam::Mat3::from_quat(rb.rotation() * props.principal_inertia_local_frame);
                    let world_inertia = r * glam::Mat3::from_diagonal(props.principal_inertia()) * r.transpose();
                    let w = rb.angvel();
                    LinkData {
                        jacobian: mb.body_jacobian(id).clone(),
                        mass: props.mass(),
                        inertia: Matrix3::from_column_slice(&world_inertia.to_cols_array()),
                        angvel: rapier3d::na::Vector3::new(w.x, w.y, w.z),
                        reach: (link.assembly_id() + link.joint().ndofs()).min(ndofs),
                    }
                })
                .collect();
            MultibodyData { links, ndofs }
        })
        .collect()
}

/// `[v]x`, the cross-product matrix.
fn cross_matrix(v: &rapier3d::na::Vector3<f32>) -> Matrix3<f32> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// `G = [w]x I - [I w]x`, the derivative of the gyroscopic torque.
fn gyroscopic(link: &LinkData) -> Matrix3<f32> {
    cross_matrix(&link.angvel) * link.inertia - cross_matrix(&(link.inertia * link.angvel))
}

/// `diag(m I, inertia)`.
fn spatial_mass(mass: f32, inertia: &Matrix3<f32>) -> Matrix6<f32> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).fill_diagonal(mass);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(inertia);
    m
}

/// A multibody's two matrices, `M` and `M_acc`.
type Pair = (DMatrix<f32>, DMatrix<f32>);

/// One way of building every multibody's pair.
type Build = fn(&[MultibodyData], &mut [Pair]);

/// The matrices of every multibody, kept between builds (rapier keeps its own).
fn matrices(data: &[MultibodyData]) -> Vec<Pair> {
    data.iter().map(|mb| (DMatrix::zeros(mb.ndofs, mb.ndofs), DMatrix::zeros(mb.ndofs, mb.ndofs))).collect()
}

/// rapier's way: two quadforms per link over every column.
fn as_rapier(data: &[MultibodyData], out: &mut [Pair]) {
    for (mb, (mass, acc)) in data.iter().zip(out.iter_mut()) {
        mass.fill(0.0);
        acc.fill(0.0);
        for link in &mb.links {
            let augmented = link.inertia + gyroscopic(link) * DT;
            mass.quadform(1.0, &spatial_mass(link.mass, &link.inertia), &link.jacobian, 1.0);
            acc.quadform(1.0, &spatial_mass(link.mass, &augmented), &link.jacobian, 1.0);
        }
    }
}

/// Item 1: the same two quadforms on the block the link's Jacobian reaches.
fn reach(data: &[MultibodyData], out: &mut [Pair]) {
    for (mb, (mass, acc)) in data.iter().zip(out.iter_mut()) {
        mass.fill(0.0);
        acc.fill(0.0);
        for link in &mb.links {
            let w = link.reach;
            let j = link.jacobian.columns(0, w);
            let augmented = link.inertia + gyroscopic(link) * DT;
            mass.view_mut((0, 0), (w, w)).quadform(1.0, &spatial_mass(link.mass, &link.inertia), &j, 1.0);
            acc.view_mut((0, 0), (w, w)).quadform(1.0, &spatial_mass(link.mass, &augmented), &j, 1.0);
        }
    }
}

/// Items 1 and 2: one quadform on the reached block, and the accelerated matrix as the first plus
/// `dt J_w^T G J_w`.
fn reach_one_quadform(data: &[MultibodyData], out: &mut [Pair]) {
    for (mb, (mass, acc)) in data.iter().zip(out.iter_mut()) {
        mass.fill(0.0);
        for link in &mb.links {
            let w = link.reach;
            let j = link.jacobian.columns(0, w);
            mass.view_mut((0, 0), (w, w)).quadform(1.0, &spatial_mass(link.mass, &link.inertia), &j, 1.0);
        }
        acc.copy_from(mass);
        for link in &mb.links {
            let w = link.reach;
            let jw = link.jacobian.view((3, 0), (3, w));
            acc.view_mut((0, 0), (w, w)).quadform(DT, &gyroscopic(link), &jw, 1.0);
        }
    }
}

/// The largest difference between two sets of matrices, relative to the largest entry.
fn relative_difference(a: &[Pair], b: &[Pair]) -> f32 {
    let scale = a.iter().map(|(m, n)| m.amax().max(n.amax())).fold(0.0_f32, f32::max);
    let diff = a.iter().zip(b).map(|((m, n), (p, q))| (m - p).amax().max((n - q).amax())).fold(0.0_f32, f32::max);
    diff / scale
}

/// The data, checked: the prototypes build rapier's matrices.
fn checked_data(count: usize, links: usize) -> Vec<MultibodyData> {
    let data = rapier_data(count, links);
    let (mut expected, mut item1, mut items12) = (matrices(&data), matrices(&data), matrices(&data));
    as_rapier(&data, &mut expected);
    reach(&data, &mut item1);
    reach_one_quadform(&data, &mut items12);
    for (name, got) in [("reach", &item1), ("reach_one_quadform", &items12)] {
        let d = relative_difference(&expected, got);
        assert!(d < 1e-5, "{name} differs from rapier's sums by {d:e} of the largest entry");
    }
    data
}

fn run(bencher: divan::Bencher, (count, links): (usize, usize), build: Build) {
    let data = checked_data(count, links);
    let mut out = matrices(&data);
    bencher.counter(divan::counter::ItemsCount::new(count * links)).bench_local(|| build(&data, &mut out));
}

#[divan::bench(args = CASES)]
fn as_rapier_quadforms(bencher: divan::Bencher, case: (usize, usize)) {
    run(bencher, case, as_rapier);
}

#[divan::bench(args = CASES)]
fn reach_quadforms(bencher: divan::Bencher, case: (usize, usize)) {
    run(bencher, case, reach);
}

#[divan::bench(args = CASES)]
fn reach_one_quadform_and_gyroscopic(bencher: divan::Bencher, case: (usize, usize)) {
    run(bencher, case, reach_one_quadform);
}
