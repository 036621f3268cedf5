//! The handle's step and reads allocate nothing of their own once the first step has run. This
//! crate's unit tests count allocations (allocation-counter is their global allocator). rapier's
//! multibody allocates at every step (nekton_core's own test leaves those out and holds the
//! engine's part of the step to none), so the handle's steps are held to exactly what stepping
//! the engine itself allocates, on a twin at the same state; the reads, which do not touch
//! rapier, to none at all.

use super::Simulation;
use glam::DVec3;
use nekton_core::hydro::Wrench;
use nekton_core::{GaitParameter, JointState, LinkState, RobotSummary};
use nekton_scene::{Registry, SceneSource};

/// A servoed, dragged three-link chain on an undulation, every kind of held command on it.
const SCENE: &str = r#"(
    version: 1,
    duration: 1.0,
    robots: [(
        name: "eel",
        morphology: "chain",
        pose: (position: (0.0, 0.0, 1.0)),
        gait: PhaseLag(amplitude_deg: 20.0, frequency: 2.0, phase_lag_deg: 60.0),
        params: (
            links: [
                (name: "head", shape: Ellipsoid(semi_axes: (0.05, 0.02, 0.025)), mass: 0.1,
                 drag: [Quadratic(cd: (0.1, 1.0, 1.0))]),
                (name: "mid", shape: Ellipsoid(semi_axes: (0.04, 0.02, 0.025)), mass: 0.08,
                 drag: [Quadratic(cd: (0.1, 1.0, 1.0))]),
                (name: "tail", shape: Ellipsoid(semi_axes: (0.03, 0.015, 0.02)), mass: 0.05,
                 drag: [Quadratic(cd: (0.1, 1.0, 1.0))]),
            ],
            joints: [
                (name: "j1", parent: "head", child: "mid", kind: Revolute(axis: (0.0, 0.0, 1.0)),
                 parent_anchor: (-0.05, 0.0, 0.0), child_anchor: (0.04, 0.0, 0.0),
                 servo: (stiffness: 2.0, damping: 0.02, max_torque: 1.0)),
                (name: "j2", parent: "mid", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0)),
                 parent_anchor: (-0.04, 0.0, 0.0), child_anchor: (0.03, 0.0, 0.0),
                 servo: (stiffness: 2.0, damping: 0.02, max_torque: 1.0)),
            ],
        ),
    )],
)"#;

fn steered() -> Simulation {
    let source = SceneSource::new("eel.ron", SCENE);
    let mut sim = Simulation::from_source(&source, &Registry::with_builtins(), &[]).expect("the scene builds");
    let eel = sim.robot("eel").expect("the eel");
    let (j1, j2) = (sim.joint(eel, "j1").expect("j1"), sim.joint(eel, "j2").expect("j2"));
    sim.hold_joint_target(j1, 0.2, 0.0).expect("a target");
    sim.hold_joint_torque(j2, 0.01).expect("a torque");
    sim.hold_load(sim.link(eel, "tail").expect("the tail"), DVec3::new(0.0, 0.01, 0.0), DVec3::ZERO).expect("a load");
    sim.set_gait(eel, GaitParameter::Frequency, 2.5).expect("a frequency");
    sim
}

#[test]
fn the_handles_step_and_reads_allocate_nothing_of_their_own() {
    let (mut handle, mut twin) = (steered(), steered());
    let eel = handle.robot("eel").expect("the eel");
    let models = handle.force_model_names().count();
    let (mut roots, mut links, mut joints) =
        ([LinkState::default()], [LinkState::default(); 3], [JointState::default(); 2]);
    let mut wrenches = vec![Wrench::ZERO; 3 * models];
    let mut summary = RobotSummary::default();
    let mut read = |sim: &Simulation| {
        sim.read_roots(&mut roots).expect("one root");
        sim.read_links(eel, &mut links).expect("three links");
        sim.read_joints(eel, &mut joints).expect("two joints");
        sim.read_wrenches(eel, &mut wrenches).expect("three links of models");
        sim.read_summary(eel, &mut summary);
    };
    // The first steps grow every buffer once (and the first summary its names).
    handle.step(200).expect("steps");
    twin.step(200).expect("steps");
    read(&handle);
    let reads = allocation_counter::measure(|| {
        for _ in 0..300 {
            read(&handle);
        }
    });
    let by_handle = allocation_counter::measure(|| {
        for _ in 0..300 {
            handle.step(1).expect("steps");
            read(&handle);
        }
    });
    let by_engine = allocation_counter::measure(|| {
        for _ in 0..300 {
            twin.engine.step().expect("steps");
        }
    });
    // The counter counts: a Vec made here is seen (else a count of 0 would prove nothing).
    let seen = allocation_counter::measure(|| drop(std::hint::black_box(vec![1_u8; 8])));
    assert_eq!(seen.count_total, 1);
    assert_eq!(reads.count_total, 0, "300 reads allocated: {reads:?}");
    assert_eq!(by_handle.count_total, by_engine.count_total, "the handle's steps and the engine's differ");
    assert_eq!(by_handle.bytes_total, by_engine.bytes_total);
    assert!(summary.forward_speed.is_finite() && joints[0].angle != 0.0, "{summary:?} {joints:?}");
}
