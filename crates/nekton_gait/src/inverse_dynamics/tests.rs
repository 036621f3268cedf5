use super::*;
use glam::DQuat;
use std::f64::consts::TAU;

/// The textbook planar arm (Spong, Hutchinson and Vidyasagar, *Robot Modeling and Control*, 2nd
/// ed., section 6.4, "two-link planar elbow manipulator"): link masses 1 and 0.5 kg, the first
/// 0.2 m long, both centres 0.1 m from their joints, inertias about their centres 0.004 and 0.002
/// kg m^2, in a vertical plane (x-z, gravity 9.81 m/s^2 along -z), both joints about -y so that a
/// positive angle lifts the link from the horizontal.
const M: [f64; 2] = [1.0, 0.5];
const L1: f64 = 0.2;
const LC: f64 = 0.1;
const INERTIA: [f64; 2] = [0.004, 0.002];
const G: f64 = 9.81;

fn planar_arm(q: [f64; 2], qd: [f64; 2]) -> Vec<TreeLink> {
    let axis = -DVec3::Y;
    let towards = |angle: f64| DVec3::new(angle.cos(), 0.0, angle.sin());
    let elbow = L1 * towards(q[0]);
    let link = |i: usize, parent, anchor: DVec3, angle: f64, rate: f64| {
        // The link's own x along its length; its moment about the joint axis is the textbook's.
        let rotation = DQuat::from_axis_angle(axis, angle);
        let inertia = DMat3::from_quat(rotation)
            * DMat3::from_diagonal(DVec3::new(1e-4, INERTIA[i], INERTIA[i]))
            * DMat3::from_quat(rotation.inverse());
        let omega = axis * rate;
        TreeLink {
            parent,
            centre: anchor + LC * towards(angle),
            angular_velocity: omega,
            inertia: SpatialInertia::rigid(M[i], inertia),
            bias_force: DVec3::ZERO,
            bias_torque: omega.cross(inertia * omega),
            applied_force: DVec3::new(0.0, 0.0, -M[i] * G),
            applied_torque: DVec3::ZERO,
            anchor,
            dofs: vec![Dof { motion: DofMotion::Rotation(axis), actuated: true, armature: 0.0 }],
        }
    };
    vec![link(0, None, DVec3::ZERO, q[0], qd[0]), link(1, Some(0), elbow, q[0] + q[1], qd[0] + qd[1])]
}

#[test]
fn a_fixed_planar_arm_needs_the_textbook_torques() {
    // q1 = 0.5 sin(w t), q2 = -0.6 cos(w t), w = 2 pi rad/s. By hand with the textbook's
    //   d11 = m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2) + I1 + I2,
    //   d12 = m2 (lc2^2 + l1 lc2 cos q2) + I2,  d22 = m2 lc2^2 + I2,  h = -m2 l1 lc2 sin q2,
    //   tau1 = d11 qdd1 + d12 qdd2 + 2 h qd1 qd2 + h qd2^2 + (m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2),
    //   tau2 = d12 qdd1 + d22 qdd2 - h qd1^2 + m2 lc2 g cos(q1 + q2):
    // at t = 1.125 s (w t = 2.25 pi): q = (0.353553, -0.424264), qd = (2.221441, 2.665730),
    //   qdd = (-13.957728, 16.749274), d = (0.0592268, 0.0161134, 0.007), h = 0.00411650,
    //   gravity (2.329921, 0.489274): tau = (1.851143, 0.361298);
    // at t = 1.25 s: q = (0.5, 0), qd = (0, 3.769911), qdd = (-19.739209, 0), d = (0.061, 0.017,
    //   0.007), h = 0, gravity (2.152271, 0.430454): tau = (0.948179, 0.094888);
    // at t = 1.5 s: q = (0, 0.6), qd = (-3.141593, 0), qdd = (0, -23.687051), d = (0.0575067,
    //   0.0152534, 0.007), h = -0.00564642, gravity (2.366827, 0.404827): tau = (2.005520, 0.294746).
    let w = TAU;
    let mut id = InverseDynamics::default();
    let mut torques = Vec::new();
    for (t, expected) in [(1.125, [1.851143, 0.361298]), (1.25, [0.948179, 0.094888]), (1.5, [2.005520, 0.294746])] {
        let (s, c) = (w * t).sin_cos();
        let q = [0.5 * s, -0.6 * c];
        let qd = [0.5 * w * c, 0.6 * w * s];
        let qdd = [-0.5 * w * w * s, 0.6 * w * w * c];
        id.torques(&planar_arm(q, qd), &qdd, &mut torques).expect("a fixed arm");
        for (got, want) in torques.iter().zip(expected) {
            assert!((got - want).abs() < 1e-6, "t = {t}: {torques:?} against {expected:?}");
        }
    }
}

/// The arm's first link set free (a floating base): six unactuated degrees of freedom at its
/// centre, the elbow actuated, everything turning in three dimensions.
fn floating_arm() -> Vec<TreeLink> {
    let mut links = planar_arm([0.3, -0.7], [0.4, 1.1]);
    let tilt = DQuat::from_euler(glam::EulerRot::XYZ, 0.2, -0.1, 0.4);
    for link in &mut links {
        link.centre = tilt * link.centre;
        link.anchor = tilt * link.anchor;
        let r = DMat3::from_quat(tilt);
        link.inertia.angular = r * link.inertia.angular * r.transpose();
        link.angular_velocity = tilt * link.angular_velocity + DVec3::new(0.5, -0.3, 0.2);
        let omega = link.angular_velocity;
        link.bias_torque = omega.cross(link.inertia.angular * omega);
        for dof in &mut link.dofs {
            if let DofMotion::Rotation(s) = dof.motion {
                dof.motion = DofMotion::Rotation(tilt * s);
            }
        }
    }
    let free = |motion| Dof { motion, actuated: false, armature: 0.0 };
    links[0].anchor = links[0].centre;
    links[0].dofs = [DVec3::X, DVec3::Y, DVec3::Z]
        .into_iter()
        .map(|e| free(DofMotion::Translation(e)))
        .chain([DVec3::X, DVec3::Y, DVec3::Z].into_iter().map(|e| free(DofMotion::Rotation(e))))
        .collect();
    links
}

#[test]
fn a_floating_base_moves_so_that_momentum_changes_only_by_the_applied_forces() {
    // Whatever the elbow's torque, the robot's linear momentum changes at the rate of its weight,
    // sum m_i a_i = sum m_i g, and its angular momentum about the centre of mass G does not change
    // (uniform gravity has no moment about G): sum (c_i - G) x m_i a_i + I_i alpha_i
    // + omega_i x I_i omega_i = 0.
    let links = floating_arm();
    let mut id = InverseDynamics::default();
    let mut torques = Vec::new();
    id.torques(&links, &[2.5], &mut torques).expect("solves");
    let mut qdd = id.unactuated_accelerations().to_vec();
    assert_eq!(qdd.len(), 6);
    qdd.push(2.5);
    let accelerations = id.accelerations(&links, &qdd).expect("one per dof").to_vec();
    let mass: f64 = M.iter().sum();
    let centre = links.iter().zip(M).map(|(l, m)| m * l.centre).sum::<DVec3>() / mass;
    let (mut rate, mut turning) = (DVec3::ZERO, DVec3::ZERO);
    for ((link, m), (a, alpha)) in links.iter().zip(M).zip(accelerations) {
        rate += m * a;
        let omega = link.angular_velocity;
        turning += (link.centre - centre).cross(m * a)
            + link.inertia.angular * alpha
            + omega.cross(link.inertia.angular * omega);
    }
    assert!((rate - DVec3::new(0.0, 0.0, -mass * G)).length() < 1e-9, "dp/dt = {rate}");
    assert!(turning.length() < 1e-9, "dH/dt = {turning}");
    // The torque grows with the commanded acceleration by the elbow's inertia with the base free,
    // positive and below the 0.002 + 0.5 * 0.1^2 = 0.007 kg m^2 it has on a fixed base.
    let driven = torques[0];
    id.torques(&links, &[0.0], &mut torques).expect("solves");
    let inertia = (driven - torques[0]) / 2.5;
    assert!(inertia > 1e-3 && inertia < 0.007, "{inertia} kg m^2");
}

#[test]
fn a_free_body_alone_accelerates_as_its_applied_force_and_moment_say() {
    // One free link, no joint: a = F / m and alpha = I^-1 (N - omega x I omega), worked by hand
    // for m = 2 kg, I = diag(1, 2, 4) kg m^2, F = (2, 0, -4) N, N = (0, 3, 0) N m and
    // omega = (1, 0, 1) rad/s: omega x I omega = (1, 0, 1) x (1, 0, 4) = (0, -3, 0), so
    // a = (1, 0, -2) m/s^2 and alpha = (0, (3 + 3) / 2, 0) = (0, 3, 0) rad/s^2.
    let inertia = DMat3::from_diagonal(DVec3::new(1.0, 2.0, 4.0));
    let omega = DVec3::new(1.0, 0.0, 1.0);
    let free = |motion| Dof { motion, actuated: false, armature: 0.0 };
    let link = TreeLink {
        parent: None,
        centre: DVec3::new(3.0, 1.0, -2.0),
        angular_velocity: omega,
        inertia: SpatialInertia::rigid(2.0, inertia),
        bias_force: DVec3::ZERO,
        bias_torque: omega.cross(inertia * omega),
        applied_force: DVec3::new(2.0, 0.0, -4.0),
        applied_torque: DVec3::new(0.0, 3.0, 0.0),
        anchor: DVec3::new(3.0, 1.0, -2.0),
        dofs: [DofMotion::Translation(DVec3::X), DofMotion::Translation(DVec3::Y), DofMotion::Translation(DVec3::Z)]
            .into_iter()
            .chain([DVec3::X, DVec3::Y, DVec3::Z].map(DofMotion::Rotation))
            .map(free)
            .collect(),
    };
    let mut id = InverseDynamics::default();
    let mut torques = Vec::new();
    id.torques(std::slice::from_ref(&link), &[], &mut torques).expect("solves");
    assert!(torques.is_empty());
    let got = id.unactuated_accelerations();
    for (g, want) in got.iter().zip([1.0, 0.0, -2.0, 0.0, 3.0, 0.0]) {
        assert!((g - want).abs() < 1e-12, "{got:?}");
    }
}

#[test]
fn a_rotor_inertia_adds_its_torque_and_a_bad_tree_is_named() {
    // A rotor of 0.01 kg m^2 on the shoulder adds 0.01 qdd1 to tau1: at t = 1.25 s of the test
    // above, 0.01 * -19.739209 = -0.197392 N m, so tau1 = 0.948179 - 0.197392 = 0.750787.
    let (s, c) = (TAU * 1.25f64).sin_cos();
    let mut links = planar_arm([0.5 * s, -0.6 * c], [0.5 * TAU * c, 0.6 * TAU * s]);
    links[0].dofs[0].armature = 0.01;
    let mut id = InverseDynamics::default();
    let mut torques = Vec::new();
    id.torques(&links, &[-0.5 * TAU * TAU * s, 0.6 * TAU * TAU * c], &mut torques).expect("solves");
    assert!((torques[0] - 0.750787).abs() < 1e-6, "{torques:?}");
    assert_eq!(
        id.torques(&links, &[1.0], &mut torques),
        Err(InverseDynamicsError::CommandCount { expected: 2, got: 1 })
    );
    links[1].parent = Some(1);
    assert_eq!(
        id.torques(&links, &[1.0, 1.0], &mut torques),
        Err(InverseDynamicsError::ParentNotBefore { link: 1, parent: 1 })
    );
    links[1].parent = Some(0);
    links[1].dofs[0].motion = DofMotion::Translation(DVec3::X);
    assert_eq!(
        id.torques(&links, &[1.0, 1.0], &mut torques),
        Err(InverseDynamicsError::TranslationOnChild { link: 1 })
    );
}
