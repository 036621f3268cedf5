//! Determinism against the ECS's storage: a link between several servoed joints (paper 001's fish:
//! its head carries the body joint and both pectoral fins' joints) sums their torques robot by
//! robot, in each robot's spec order of joints, so joints moved to another archetype (a
//! component a plugin puts on them, a resource the engine adds) leave every number the same, bit
//! for bit. Before this, the sum followed the order the ECS stored the joints in: a second
//! resource changed the last digits of the actuator column of `--forces` in 9 shipped scenes.

use crate::support::scene;
use nekton::core::bevy_ecs::prelude::{Component, Entity};
use nekton::core::{Engine, ForceModelId, Robot};

/// A marker a plugin could put on a joint: the joint's entity moves to a new archetype, which
/// the ECS iterates after the robot's other joints.
#[derive(Component)]
struct Marked;

/// Every link's state, wrench total and actuator entry, and every joint's state, printed with
/// Rust's shortest round-trip formatting (the same text exactly when the numbers have the same
/// bits).
fn fingerprint(engine: &Engine) -> Vec<String> {
    let mut out = Vec::new();
    for r in engine.link_reports() {
        let wrench = engine.link_wrench(&r.robot, &r.link).expect("a wrench");
        let state = engine.link_state(&r.robot, &r.link).expect("a state");
        out.push(format!(
            "{}/{}: {:?} {:?} {:?}",
            r.robot,
            r.link,
            state,
            wrench.total,
            wrench.of(ForceModelId::ACTUATOR)
        ));
    }
    for report in engine.robot_reports() {
        out.extend(report.joints.iter().map(|j| format!("{}/{}: {:?}", report.name, j.name, j.state)));
    }
    out
}

#[test]
fn joints_stored_in_another_order_give_the_same_bits() {
    let loaded = scene("scenes/p001_bcf_fish.ron");
    let mut plain = loaded.build_engine().expect("builds");
    let mut marked = loaded.build_engine().expect("builds");
    let world = marked.world_mut();
    let first_joints: Vec<Entity> =
        world.query::<&Robot>().iter(world).filter_map(|r| r.joints.first().copied()).collect();
    assert_eq!(first_joints.len(), 1, "the fish");
    for joint in first_joints {
        world.entity_mut(joint).insert(Marked);
    }
    for engine in [&mut plain, &mut marked] {
        for _ in 0..500 {
            engine.step().expect("steps");
        }
    }
    let (a, b) = (fingerprint(&plain), fingerprint(&marked));
    assert!(a.len() > 8, "every link and joint is compared: {a:?}");
    assert_eq!(a.len(), b.len(), "the same links and joints both ways");
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x, y, "the same bits whatever order the ECS stores the joints in");
    }
}
