//! A lab's own crate, outside the engine's: its [`LabPlugin`] adds
//! - a morphology, `eel`: a chain of identical capsule segments with a servo at every joint and
//!   Kelasidi's slender-link drag. It shows what a lab writes to add a robot: parse its own
//!   parameters (errors keep their place in the scene file because the block arrives as raw RON)
//!   and build a [`RobotBody`];
//! - a force model, `tether` ([`tether`]): an elastic line from a fixed anchor, which a scene
//!   attaches to any link of any morphology. It shows what a lab writes to add a force: its
//!   equation as a pure function, a component, a table entry, and the parser of its scene entries.
//!
//! Its own binary (`src/main.rs`) adds the plugin and hands over to the standard command line.
//! Nothing in core, scene, rerun or cli changes.
//!
//! ```ron
//! (name: "eel", morphology: "eel",
//!  gait: Serpenoid(winding_deg: 30.0, waves: 1.0, frequency: 1.0),
//!  params: (segments: 8, segment_length: 0.08, radius: 0.012,
//!           c_f: 0.03, c_d: 2.0,
//!           servo: (stiffness: 2.0, damping: 0.02, max_torque: 0.5)))
//! ```

use nekton_scene::prelude::*;
use serde::Deserialize;

pub mod tether;

/// The lab's plugin: the `eel` morphology and the `tether` force model.
pub struct LabPlugin;

impl Plugin for LabPlugin {
    fn name(&self) -> &str {
        "lab"
    }

    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
        registry.register_morphology(Eel)?;
        registry.add_link_force_model(tether::tether_info(), tether::tether_force, tether::TetherAttachment)?;
        Ok(())
    }
}
/// The `eel` morphology.
pub struct Eel;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EelParams {
    segments: usize,
    segment_length: f64,
    radius: f64,
    #[serde(default = "neutral")]
    density: f64,
    c_f: f64,
    c_d: f64,
    servo: ServoSpec,
}

fn neutral() -> f64 {
    1000.0
}

impl Morphology for Eel {
    fn name(&self) -> &str {
        "eel"
    }

    fn description(&self) -> &str {
        "a chain of capsule segments with servos and slender-link drag (the lab example)"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let p: EelParams = ctx.source.parse(params)?;
        let c = ctx.checker(params);
        if p.segments < 2 {
            return Err(c.error("segments", format!("expected at least 2 segments, got {}", p.segments)));
        }
        for (key, value) in [("segment_length", p.segment_length), ("radius", p.radius), ("density", p.density)] {
            c.positive(key, value)?;
        }
        if p.segment_length < 2.0 * p.radius {
            return Err(c.error("segment_length", format!("expected at least 2 radius = {}", 2.0 * p.radius)));
        }
        let rho = ctx.water.density;
        let shape = Shape::Capsule { radius: p.radius, length: p.segment_length };
        let mass = p.density * shape.volume();
        let half = 0.5 * p.segment_length;
        let link = |i: usize| {
            LinkSpec::new(format!("s{}", i + 1), shape, mass)
                .with_added_mass(
                    added_mass::for_shape(rho, &shape),
                    "general-ellipsoid integrals on the enclosing ellipsoid",
                )
                .with_drag(vec![DragLaw::Slender(SlenderDrag::for_link(rho, half, p.radius, p.radius, p.c_f, p.c_d))])
        };
        let servo = p.servo.check(&c, "servo")?;
        let links: Vec<LinkSpec> = (0..p.segments).map(link).collect();
        let joints = (1..p.segments)
            .map(|i| JointSpec {
                name: format!("j{i}"),
                parent: i - 1,
                child: i,
                kind: JointKind::Revolute { axis: DVec3::Z },
                parent_anchor: DVec3::new(-half, 0.0, 0.0),
                child_anchor: DVec3::new(half, 0.0, 0.0),
                servo: Some(servo),
                range: None,
                motor: None,
            })
            .collect();
        Ok(RobotBody::new(links, joints))
    }
}

#[cfg(test)]
#[allow(clippy::print_stdout)] // tests print the numbers they measure
mod tests {
    use super::*;
    use nekton_scene::{Registry, SceneSource, load_scene_str};

    const SCENE: &str = include_str!("../eel.ron");

    fn registry() -> Registry {
        let mut registry = Registry::with_builtins();
        registry.add(&LabPlugin).expect("registers");
        registry
    }

    fn settled_body_lengths_per_second(text: &str) -> f64 {
        let scene = load_scene_str(SceneSource::new("eel.ron", text), &registry()).expect("valid");
        let mut engine = scene.build_engine().expect("builds");
        for _ in 0..8000 {
            engine.step().expect("no divergence");
        }
        let summary = &engine.summaries()[0];
        println!(
            "eel: U = {} m/s, {} BL/s over {} cycles",
            summary.forward_speed, summary.body_lengths_per_second, summary.cycles
        );
        assert!(summary.cycles >= 4, "whole cycles after settling: {}", summary.cycles);
        summary.body_lengths_per_second
    }

    #[test]
    fn an_eel_swims_against_its_body_wave() {
        // A tail-ward wave with normal drag far above tangential drag pushes the body head first
        // (+x, its initial heading); the same wave sent head-ward (a phase-lag gait with the
        // serpenoid's amplitude 2 * 30 * sin(pi / 8) = 22.96 deg and lag -45 deg) pushes it tail
        // first. The bound 0.05 body lengths per second is a tenth of what the serpenoid gives.
        let forward = settled_body_lengths_per_second(SCENE);
        assert!(forward > 0.05, "swims head first: {forward} BL/s");
        let reversed = SCENE.replace(
            "gait: Serpenoid(winding_deg: 30.0, waves: 1.0, frequency: 1.0)",
            "gait: PhaseLag(amplitude_deg: 22.96, frequency: 1.0, phase_lag_deg: -45.0)",
        );
        assert_ne!(reversed, SCENE);
        let backward = settled_body_lengths_per_second(&reversed);
        assert!(backward < -0.05, "a head-ward wave swims tail first: {backward} BL/s");
    }

    #[test]
    fn the_plugins_own_errors_are_located_in_the_scene_file() {
        let text = SCENE.replace("segments: 8", "segmnets: 8");
        let error = load_scene_str(SceneSource::new("eel.ron", text), &registry()).map(|_| ()).expect_err("rejected");
        let shown = error.to_string();
        let line = SCENE.lines().position(|l| l.contains("segments: 8")).expect("in the scene") + 1;
        assert!(shown.starts_with(&format!("eel.ron:{line}:")), "{shown}");
        assert!(shown.contains("segmnets"), "{shown}");
    }

    #[test]
    fn without_registration_the_morphology_is_unknown() {
        let error = load_scene_str(SceneSource::new("eel.ron", SCENE), &Registry::with_builtins())
            .map(|_| ())
            .expect_err("rejected")
            .to_string();
        assert!(error.contains("unknown morphology `eel`; registered: chain"), "{error}");
    }
}
