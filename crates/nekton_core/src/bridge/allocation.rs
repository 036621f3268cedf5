//! Issue 13, goal 6: Nekton's part of the steady-state step allocates nothing. This crate's unit
//! tests count allocations per thread (allocation-counter is their global allocator), and rapier's
//! own allocations are left out by [`super::rapier_part`]: its multibody allocates at every step,
//! which is rapier's to fix (docs/physics.md section 2.8 (g), "Cost").

use crate::components::JointKind;
use crate::control::Gait;
use crate::engine::{Engine, EngineSettings};
use crate::forces::DragLaw;
use crate::spawn::{DeploymentSpec, JointSpec, LinkSpec, LoadSpec, Mount, RobotSpec};
use glam::{DQuat, DVec3};
use nekton_gait::{Envelope, PdGains, PhaseLagWave};
use nekton_hydro::Shape;
use nekton_hydro::added_mass::ellipsoid;
use nekton_hydro::drag::QuadraticDrag;
use nekton_hydro::reactive::lateral_strip_added_mass;

const RHO: f64 = 1000.0;

/// A servoed chain of four ellipsoids (each with its own anisotropic added mass, drag and
/// buoyancy) whose last link carries a deploying fin (a trailing edge and tapered strips, blending
/// from its folded added mass), on a gait that switches from an undulation to a weighted one,
/// its servos under computed torque.
fn chain(name: &str, x: f64) -> RobotSpec {
    let half = [0.06, 0.04, 0.035, 0.025];
    let links = half
        .iter()
        .enumerate()
        .map(|(k, &a)| {
            let r = DVec3::new(a, 0.02, 0.025);
            let shape = Shape::Ellipsoid { semi_axes: r };
            let drag = QuadraticDrag::from_coefficients(RHO, DVec3::new(0.05, 1.0, 1.0), shape.projected_areas());
            let link = LinkSpec::new(format!("l{k}"), shape, 0.9 * RHO * shape.volume())
                .neutral_in(RHO)
                .with_added_mass(ellipsoid(RHO, r), "ellipsoid")
                .with_drag(vec![DragLaw::Quadratic(drag)]);
            if k == 3 {
                link.with_retracted_added_mass(ellipsoid(RHO, r), "ellipsoid")
                    .with_added_mass(lateral_strip_added_mass(RHO, 2.0 * a, (0.04, 0.1), (0.0, 0.0)), "strips")
                    .with_trailing_edge(nekton_hydro::reactive::section_added_mass(RHO, 0.1))
            } else {
                link
            }
        })
        .collect();
    let servo = PdGains::pd(2.0, 0.02, 1.0);
    let joints = (1..4)
        .map(|k| JointSpec {
            name: format!("j{k}"),
            parent: k - 1,
            child: k,
            kind: JointKind::Revolute { axis: DVec3::Z },
            parent_anchor: DVec3::new(-half[k - 1], 0.0, 0.0),
            child_anchor: DVec3::new(half[k], 0.0, 0.0),
            servo: Some(servo),
            range: None,
            motor: None,
        })
        .collect();
    let wave = |amplitude: f64, phase_lag: f64| PhaseLagWave {
        amplitude,
        frequency: 2.0,
        phase_lag,
        offset: 0.0,
        envelope: Envelope::Lateral,
        ramp: 0.1,
    };
    let gait = Gait::Switch {
        from: Box::new(Gait::PhaseLag(wave(0.4, 1.0))),
        to: Box::new(Gait::Weighted(Box::new(Gait::PhaseLag(wave(0.3, 0.8))), vec![0.0, 0.5, 1.0])),
        at: 0.2,
        blend: 0.4,
    };
    RobotSpec {
        gait: Some(gait),
        control: crate::Control::ComputedTorque,
        deployment: Some(DeploymentSpec { deploy: vec![3], retract: Vec::new(), at: 0.2, blend: 0.4 }),
        ..free(name, x, links, joints)
    }
}

/// A free robot of these links and joints at `(x, 0, 1)`, with nothing else.
fn free(name: &str, x: f64, links: Vec<LinkSpec>, joints: Vec<JointSpec>) -> RobotSpec {
    RobotSpec {
        name: name.to_owned(),
        morphology: "chain".to_owned(),
        position: DVec3::new(x, 0.0, 1.0),
        rotation: DQuat::IDENTITY,
        velocity: DVec3::ZERO,
        mount: Mount::Free,
        mount_armature: Vec::new(),
        mount_anchor: DVec3::ZERO,
        start: crate::StartMotion::default(),
        links,
        joints,
        gait: None,
        control: crate::Control::Pd,
        loads: Vec::new(),
        metrics: None,
        deployment: None,
    }
}

/// One free link whose added mass has a force-moment coupling (tapered strips: the free body's
/// six-row correction), pushed sideways throughout.
fn tapered(name: &str, x: f64) -> RobotSpec {
    let shape = Shape::Capsule { radius: 0.015, length: 0.2 };
    let link = LinkSpec::new("tail", shape, RHO * shape.volume())
        .neutral_in(RHO)
        .with_added_mass(lateral_strip_added_mass(RHO, shape.length(), (0.03, 0.08), (0.0, 0.0)), "strips");
    RobotSpec {
        loads: vec![LoadSpec {
            link: 0,
            force: DVec3::new(0.0, 0.01, 0.0),
            torque: DVec3::ZERO,
            start: 0.0,
            end: 10.0,
        }],
        ..free(name, x, vec![link], Vec::new())
    }
}

#[test]
fn nektons_part_of_the_steady_state_step_allocates_nothing() {
    let mut engine = Engine::new(EngineSettings::default()).expect("default settings");
    for spec in [chain("a", 0.0), chain("b", 0.5), tapered("c", 1.0)] {
        engine.spawn_robot(spec).expect("a valid robot");
    }
    // Past the switch and the deployment (0.2 s to 0.6 s), and once through every buffer's growth.
    for _ in 0..700 {
        engine.step().expect("steps");
    }
    let counted = allocation_counter::measure(|| {
        for _ in 0..300 {
            engine.step().expect("steps");
        }
    });
    // The counter counts: a Vec made here is seen (else a count of 0 would prove nothing).
    let seen = allocation_counter::measure(|| drop(std::hint::black_box(vec![1_u8; 8])));
    assert_eq!(seen.count_total, 1);
    assert_eq!(counted.count_total, 0, "Nekton's part of 300 steps allocated: {counted:?}");
}

#[test]
fn nektons_part_of_the_step_allocates_nothing_on_several_threads_either() {
    // The same robots in three partitions, stepped on three threads: what the calling thread does
    // (the ECS systems, handing the partitions to the threads) allocates nothing of Nekton's. The
    // counter counts this thread; the partitions run the code counted above. What it sees is
    // rayon's queue of jobs handed in from outside its threads (crossbeam-deque's `Injector`):
    // one block of 63 slots of 24 bytes and a pointer, 1520 bytes, each time 63 jobs have
    // passed, so at most ceil(300 / 63) = 5 blocks in 300 steps.
    let settings = EngineSettings { threads: 3, ..EngineSettings::default() };
    let mut engine = Engine::new(settings).expect("three threads");
    for spec in [chain("a", 0.0), chain("b", 0.5), tapered("c", 1.0)] {
        engine.spawn_robot(spec).expect("a valid robot");
    }
    assert_eq!(engine.partitions(), 3);
    for _ in 0..700 {
        engine.step().expect("steps");
    }
    let counted = allocation_counter::measure(|| {
        for _ in 0..300 {
            engine.step().expect("steps");
        }
    });
    assert!(counted.count_total <= 5, "300 steps on three threads allocated: {counted:?}");
    assert_eq!(counted.bytes_total, 1520 * counted.count_total, "only rayon's queue blocks: {counted:?}");
}
