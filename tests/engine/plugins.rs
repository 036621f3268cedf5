//! The plugin API from outside the engine's crates: a plugin's gait, read by name anywhere a gait
//! goes (a switch's included), and the errors of `attach` entries. (The lab example adds a force
//! model through the same API: examples/lab.)

use glam::DVec3;
use nekton::core::bevy_ecs::prelude::Component;
use nekton::core::{ExtraForce, ForceModelInfo, GaitLaw, LinkContext, LinkSpec};
use nekton::gait::JointCommand;
use nekton::hydro::Wrench;
use nekton::scene::{
    ForceAttachment, GaitContext, GaitFactory, Plugin, PluginContext, Registry, RegistryError, SceneError, SceneSource,
    load_scene_str,
};
use ron::value::RawValue;
use serde::Deserialize;

/// Holds every driven joint at one angle.
#[derive(Clone, Debug)]
struct Hold(f64);

impl GaitLaw for Hold {
    fn period(&self) -> Option<f64> {
        None
    }

    fn commands(&mut self, joints: usize, _t: f64, _dt: f64) -> Vec<JointCommand> {
        vec![JointCommand { angle: self.0, rate: 0.0 }; joints]
    }

    fn clone_box(&self) -> Box<dyn GaitLaw> {
        Box::new(self.clone())
    }
}

#[derive(Deserialize)]
#[serde(rename = "Hold", deny_unknown_fields)]
struct HoldSpec {
    angle_deg: f64,
}

struct HoldGait;

impl GaitFactory for HoldGait {
    fn name(&self) -> &str {
        "Hold"
    }

    fn description(&self) -> &str {
        "holds every driven joint at one angle"
    }

    fn build(&self, raw: &RawValue, ctx: &GaitContext<'_>) -> Result<Box<dyn GaitLaw>, SceneError> {
        let spec: HoldSpec = ctx.source.parse(raw)?;
        let angle = ctx.checker(raw).finite("angle_deg", spec.angle_deg)?;
        Ok(Box::new(Hold(angle.to_radians())))
    }
}

/// A constant push, world frame, on the links a scene attaches it to.
#[derive(Component, Clone, Copy, Debug)]
struct Nudge(DVec3);

fn nudge_force(nudge: &Nudge, _link: &LinkContext<'_>) -> Wrench {
    Wrench::new(nudge.0, DVec3::ZERO)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NudgeParams {
    force: (f64, f64, f64),
}

struct NudgeAttachment;

impl ForceAttachment for NudgeAttachment {
    fn model(&self) -> &str {
        "nudge"
    }

    fn attach(
        &self,
        params: Option<&RawValue>,
        _: &LinkSpec,
        ctx: &PluginContext<'_>,
    ) -> Result<ExtraForce, SceneError> {
        let raw = params.expect("the tests give params");
        let p: NudgeParams = ctx.source.parse(raw)?;
        Ok(ExtraForce::new("nudge", Nudge(ctx.checker(raw).finite_vec("force", p.force)?)))
    }
}

struct HoldPlugin;

impl Plugin for HoldPlugin {
    fn name(&self) -> &str {
        "hold"
    }

    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
        registry.register_gait(HoldGait)?;
        let info = ForceModelInfo::new("nudge", [0, 0, 0], true, "a constant push");
        registry.add_link_force_model(info, nudge_force, NudgeAttachment)?;
        Ok(())
    }
}

fn registry() -> Registry {
    let mut registry = Registry::with_builtins();
    registry.add(&HoldPlugin).expect("registers");
    registry
}

fn arm(gait: &str) -> String {
    format!(
        r#"(
    version: 1,
    duration: 1.0,
    gravity: 0.0,
    robots: [
        (
            name: "arm",
            morphology: "chain",
            mount: Fixed,
            gait: {gait},
            params: (
                links: [
                    (name: "base", shape: Sphere(radius: 0.02), mass: 0.03),
                    (name: "tip", shape: Capsule(radius: 0.01, length: 0.1), mass: 0.03),
                ],
                joints: [
                    (name: "j", parent: "base", child: "tip", kind: Revolute(axis: (0.0, 0.0, 1.0)),
                     parent_anchor: (-0.02, 0.0, 0.0), child_anchor: (0.05, 0.0, 0.0),
                     servo: (stiffness: 1.0, damping: 0.01, max_torque: 1.0)),
                ],
            ),
        ),
    ],
)"#
    )
}

/// The joint's target after `steps` steps.
fn target_after(text: &str, steps: u64) -> f64 {
    let scene = load_scene_str(SceneSource::new("arm.ron", text), &registry()).expect("valid");
    let mut engine = scene.build_engine().expect("builds");
    for _ in 0..steps {
        engine.step().expect("no divergence");
    }
    engine.robot_reports()[0].joints[0].target.angle
}

#[test]
fn a_plugins_gait_drives_the_joints_by_its_name() {
    // 10 deg = 0.17453293 rad.
    let target = target_after(&arm("Hold(angle_deg: 10.0)"), 5);
    assert!((target - 0.174_532_93).abs() < 1e-8, "{target}");
}

#[test]
fn a_switch_reads_a_plugins_gait_on_either_side() {
    // Held at 0 until 0.1 s, then at 20 deg with no blend: 0.34906585 rad after 0.2 s.
    let text = arm("Switch(from: Hold(angle_deg: 0.0), to: Hold(angle_deg: 20.0), at: 0.1, blend: 0.0)");
    assert_eq!(target_after(&text, 50), 0.0);
    let target = target_after(&text, 200);
    assert!((target - 0.349_065_85).abs() < 1e-8, "{target}");
}

#[test]
fn a_plugins_gait_locates_its_own_errors() {
    let text = arm("Switch(from: Hold(angle_deg: 0.0), to: Hold(angle_deg: inf), at: 0.1, blend: 0.0)");
    let error = load_scene_str(SceneSource::new("arm.ron", &text), &registry()).map(|_| ()).expect_err("refused");
    let shown = error.to_string();
    assert!(shown.starts_with("arm.ron:10:"), "{shown}");
    assert!(shown.contains("robots[arm].gait.to.angle_deg: expected a finite number, got inf"), "{shown}");
}

#[test]
fn a_gait_cannot_take_a_built_in_gaits_name() {
    struct Impostor;
    impl GaitFactory for Impostor {
        fn name(&self) -> &str {
            "Rowing"
        }
        fn description(&self) -> &str {
            "not the rowing stroke"
        }
        fn build(&self, _: &RawValue, _: &GaitContext<'_>) -> Result<Box<dyn GaitLaw>, SceneError> {
            Ok(Box::new(Hold(0.0)))
        }
    }
    let error = Registry::with_builtins().register_gait(Impostor).expect_err("refused");
    assert_eq!(error, RegistryError::GaitTaken("Rowing".to_owned()));
}

#[test]
fn an_attach_entry_names_a_registered_model_and_existing_links() {
    let with = |attach: &str| {
        arm("Hold(angle_deg: 0.0)").replace("mount: Fixed,", &format!("mount: Fixed, attach: [{attach}],"))
    };
    let error = |text: &str| {
        load_scene_str(SceneSource::new("arm.ron", text), &registry()).map(|_| ()).expect_err("refused").to_string()
    };
    let unknown = error(&with(r#"(model: "tether", links: ["tip"])"#));
    assert!(
        unknown.contains(
            "robots[arm].attach[0]: no force model `tether` to attach; registered: inertia_box, linear_damping, nudge (a plugin's"
        ),
        "{unknown}"
    );
    let no_link = error(&with(r#"(model: "nudge", links: ["tail"], params: (force: (0.0, 0.1, 0.0)))"#));
    assert!(no_link.contains("robots[arm].attach[0]: no link named `tail`; the links are `base`, `tip`"), "{no_link}");
    let bad = error(&with(r#"(model: "nudge", links: ["tip"], params: (force: (0.0, NaN, 0.0)))"#));
    assert!(bad.contains("robots[arm].attach[0].params.force: expected three finite numbers"), "{bad}");
}

#[test]
fn an_attached_model_pushes_a_chain_link_and_is_recorded() {
    // The nudge on the tip: 0.1 N along y, in the tip's wrench as the model's entry and in the
    // total (the arm is fixed at its base; gravity is off).
    let text = arm("Hold(angle_deg: 0.0)").replace(
        "mount: Fixed,",
        r#"mount: Fixed, attach: [(model: "nudge", links: ["tip"], params: (force: (0.0, 0.1, 0.0)))],"#,
    );
    let scene = load_scene_str(SceneSource::new("arm.ron", &text), &registry()).expect("valid");
    let mut engine = scene.build_engine().expect("builds");
    engine.step().expect("steps");
    let id = engine.force_models().find("nudge").expect("in the table, after the built-ins");
    assert!(id > nekton::core::ForceModelId::FLUID, "plugins' models come after the built-in ones");
    let wrench = engine.link_wrench("arm", "tip").expect("the tip");
    assert_eq!(wrench.of(id).force, DVec3::new(0.0, 0.1, 0.0));
    let base = engine.link_wrench("arm", "base").expect("the base");
    assert_eq!(base.of(id).force, DVec3::ZERO, "only the tip carries it");
    let reports = engine.link_reports();
    assert!(reports[1].models.iter().any(|m| m.name == "nudge"), "listed for inspect");
}

#[test]
fn models_put_on_a_link_after_spawning_join_the_step() {
    // A system that acts on one component joins the step once some entity carries it (a scene
    // without it does not pay for it). Here the arm carries neither the plugin's nudge
    // nor an applied load when it is built; both are put on its tip after two steps, and the next
    // step adds both, as the model entries of the tip's wrench.
    use nekton::core::bevy_ecs::prelude::Entity;
    use nekton::core::{AppliedLoad, ForceModelId, Link};
    let scene = load_scene_str(SceneSource::new("arm.ron", arm("Hold(angle_deg: 0.0)")), &registry()).expect("valid");
    let mut engine = scene.build_engine().expect("builds");
    let id = engine.force_models().find("nudge").expect("registered");
    for _ in 0..2 {
        engine.step().expect("steps");
    }
    let before = engine.link_wrench("arm", "tip").expect("the tip");
    assert_eq!((before.of(id), before.of(ForceModelId::APPLIED)), (Wrench::ZERO, Wrench::ZERO));
    let world = engine.world_mut();
    let tip = world.query::<(Entity, &Link)>().iter(world).find(|(_, l)| l.name == "tip").expect("the tip").0;
    let load = AppliedLoad { loads: vec![(DVec3::new(0.0, 0.0, 0.3), DVec3::ZERO, 0.0, 10.0)] };
    world.entity_mut(tip).insert((Nudge(DVec3::new(0.0, 0.1, 0.0)), load));
    engine.step().expect("steps");
    let after = engine.link_wrench("arm", "tip").expect("the tip");
    assert_eq!(after.of(id).force, DVec3::new(0.0, 0.1, 0.0), "the plugin's model joined the step");
    assert_eq!(after.of(ForceModelId::APPLIED).force, DVec3::new(0.0, 0.0, 0.3), "so did the applied load");
}

#[test]
fn a_morphology_of_a_name_taken_is_refused_with_its_name() {
    // A scene's `morphology: "sealion"` must mean one thing: the shipped registry already has the
    // sea lion, so adding its plugin again is refused, naming it, and the registry keeps the one
    // it had (and its plugins' list).
    let mut registry = nekton::registry();
    let before = registry.plugins().to_vec();
    let error = registry.add(&nekton_sealion::SealionPlugin).map(|_| ()).expect_err("refused");
    assert_eq!(error, RegistryError::MorphologyTaken("sealion".to_owned()));
    assert!(error.to_string().contains("a morphology named `sealion` is already registered"), "{error}");
    assert_eq!(registry.plugins(), before.as_slice());
}
