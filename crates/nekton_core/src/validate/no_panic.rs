//! No robot spec, however built, panics the engine: random specs, their numbers drawn from the
//! values that break naive code (zero, negatives, NaN, infinities, f32's limits and beyond), their
//! joints joining random links, are validated, spawned when valid, and stepped.

use crate::components::JointKind;
use crate::engine::{Engine, EngineSettings};
use crate::forces::DragLaw;
use crate::spawn::{JointSpec, LinkSpec, LoadSpec, Mount, RobotSpec};
use glam::{DQuat, DVec3};
use nekton_gait::PdGains;
use nekton_hydro::drag::QuadraticDrag;
use nekton_hydro::{AddedMassMatrices, Shape};
use proptest::prelude::*;

/// Mostly reasonable numbers, sometimes nasty ones (about one in fifty: a spec of some forty
/// numbers has none about half the time, so that valid specs are stepped too).
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        400 => 0.001..1.0f64,
        1 => Just(0.0),
        1 => Just(-1.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(1e-39),
        1 => Just(1e39),
        1 => Just(1e-300),
        1 => Just(1e300),
    ]
}

fn vector() -> impl Strategy<Value = DVec3> {
    (number(), number(), number()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn shape() -> impl Strategy<Value = Shape> {
    prop_oneof![
        number().prop_map(|radius| Shape::Sphere { radius }),
        vector().prop_map(|semi_axes| Shape::Ellipsoid { semi_axes }),
        vector().prop_map(|half_extents| Shape::Box { half_extents }),
        (number(), number()).prop_map(|(radius, straight)| Shape::Capsule { radius, length: 2.0 * radius + straight }),
        (number(), number(), number()).prop_map(|(chord, span, thickness)| Shape::Plate { chord, span, thickness }),
    ]
}

/// A servo's no-load speed: mostly none (the generator keeps about as many valid specs as before
/// the motor's limits came).
fn motor() -> impl Strategy<Value = Option<f64>> {
    proptest::option::weighted(0.1, number())
}

/// A servo's rotor inertia or deadband: mostly 0.
fn motor_extra() -> impl Strategy<Value = f64> {
    prop_oneof![20 => Just(0.0), 1 => number()]
}

fn link() -> impl Strategy<Value = LinkSpec> {
    (shape(), number(), vector(), number(), vector(), vector()).prop_map(
        |(shape, mass, inertia, volume, added, drag)| {
            // A principal inertia plus its largest component keeps the triangle inequality (a
            // random one mostly breaks it, and would leave few specs valid); the generator's
            // non-finite and negative numbers still make invalid ones.
            LinkSpec::new("l", shape, mass)
                .with_inertia(inertia + DVec3::splat(inertia.max_element()))
                .with_volume(volume)
                .with_added_mass(AddedMassMatrices::diagonal(added, added * 1e-3), "random")
                .with_drag(vec![DragLaw::Quadratic(QuadraticDrag { linear: drag, angular: DVec3::ZERO })])
        },
    )
}

/// A joint; `tree` makes it join link `k + 1` to one of the links before it.
fn joint() -> impl Strategy<Value = (bool, JointSpec)> {
    (
        proptest::bool::weighted(0.9),
        0usize..4,
        0usize..4,
        0u8..4,
        vector(),
        vector(),
        proptest::option::of((number(), number(), number(), motor(), motor_extra(), motor_extra())),
    )
        .prop_map(|(tree, parent, child, kind, axis, anchor, servo)| {
            (
                tree,
                JointSpec {
                    name: "j".to_owned(),
                    parent,
                    child,
                    kind: match kind {
                        0 => JointKind::Revolute { axis },
                        1 => JointKind::Spherical,
                        2 => JointKind::Fixed,
                        _ => JointKind::TwoAxis { first: axis, second: DVec3::Y },
                    },
                    parent_anchor: anchor * 0.1,
                    child_anchor: -anchor * 0.1,
                    servo: servo.map(|(stiffness, damping, max_torque, no_load_speed, rotor_inertia, deadband)| {
                        PdGains {
                            no_load_speed,
                            rotor_inertia,
                            deadband,
                            ..PdGains::pd(stiffness, damping, max_torque)
                        }
                    }),
                    range: None,
                    motor: None,
                },
            )
        })
}

fn robot() -> impl Strategy<Value = RobotSpec> {
    (
        proptest::collection::vec(link(), 1..4),
        proptest::collection::vec(joint(), 0..4),
        vector(),
        0u8..4,
        proptest::option::of((vector(), number(), number())),
    )
        .prop_map(|(mut links, mut joints, position, mount, load)| {
            // As many links as joints plus one (the random joints' indices may still miss).
            links.resize(joints.len() + 1, links[0].clone());
            for (i, l) in links.iter_mut().enumerate() {
                l.name = format!("l{i}");
            }
            let joints: Vec<JointSpec> = joints
                .iter_mut()
                .enumerate()
                .map(|(i, (tree, j))| {
                    j.name = format!("j{i}");
                    if *tree {
                        j.child = i + 1;
                        j.parent %= i + 1;
                    }
                    j.clone()
                })
                .collect();
            RobotSpec {
                name: "random".to_owned(),
                morphology: "random".to_owned(),
                position,
                rotation: DQuat::IDENTITY,
                velocity: DVec3::ZERO,
                mount: match mount {
                    0 => Mount::Free,
                    1 => Mount::Fixed,
                    2 => Mount::Planar,
                    _ => Mount::Hinge { axis: position, anchor: DVec3::ZERO },
                },
                mount_armature: Vec::new(),
                mount_anchor: DVec3::ZERO,
                start: crate::StartMotion::default(),
                links,
                joints,
                gait: None,
                control: crate::Control::Pd,
                loads: load
                    .map(|(force, start, end)| LoadSpec { link: 0, force, torque: DVec3::ZERO, start, end })
                    .into_iter()
                    .collect(),
                metrics: None,
                deployment: None,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn no_spec_panics_the_engine(spec in robot()) {
        let valid = spec.validate().is_ok();
        let mut engine = Engine::new(EngineSettings::default()).expect("default settings");
        let spawned = engine.spawn_robot(spec);
        // A spec the validator passes spawns; one it refuses is refused at spawn too.
        prop_assert_eq!(spawned.is_ok(), valid, "{:?}", spawned.err());
        if valid {
            for _ in 0..20 {
                if engine.step().is_err() {
                    break;
                }
            }
        }
    }
}

#[test]
#[allow(clippy::print_stdout)] // the test prints the share it measured
fn the_generator_makes_valid_and_invalid_specs() {
    // The property above steps only the specs the validator passes: the generator must make
    // plenty of both, or the property would test nothing.
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let valid =
        (0..512).filter(|_| robot().new_tree(&mut runner).expect("a spec").current().validate().is_ok()).count();
    println!("valid specs: {valid} of 512");
    assert!((64..=448).contains(&valid), "{valid} of 512 valid");
}
