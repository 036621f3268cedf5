//! A robot's force models summed over its links: which model pushes and turns the robot as a whole.
//!
//! For each force model attached to any of the robot's links, `F = sum_i F_i` and the moment about
//! the robot's centre of mass `x_c = sum_i m_i x_i / sum_i m_i` (true masses),
//! `M = sum_i (tau_i + (x_i - x_c) x F_i)`, each link's wrench `(F_i, tau_i)` about its own centre
//! of mass `x_i`; both given in the root link's frame (forward, left, up), so that `M.y` is the
//! pitching moment (positive turns the nose down) and `M.z` the yawing one (positive turns it
//! left). A joint's servo torque acts on its two links equal and opposite, so the actuator's
//! entry sums to zero about any point: what is left are the forces of the water, gravity, loads
//! and contacts.

use crate::Engine;
use crate::components::{Link, LinkState, Robot};
use crate::forces::{ForceModelId, LinkModels, LinkWrench};
use bevy_ecs::prelude::Entity;
use glam::DVec3;
use nekton_hydro::Wrench;

impl Engine {
    /// Every force model attached to a link of `robot`, in the table's order, with its force on
    /// the robot and its moment about the robot's centre of mass, in the root link's frame
    /// (module documentation); empty for an entity that is not a robot.
    #[must_use]
    pub fn robot_wrench_by_model(&self, robot: Entity) -> Vec<(ForceModelId, Wrench)> {
        let world = self.world();
        let Some(robot) = world.get::<Robot>(robot) else { return Vec::new() };
        let links: Vec<(f64, DVec3, Option<&LinkWrench>, Option<&LinkModels>)> = robot
            .links
            .iter()
            .filter_map(|&e| {
                let (link, state) = (world.get::<Link>(e)?, world.get::<LinkState>(e)?);
                Some((link.mass, state.position_f64(), world.get::<LinkWrench>(e), world.get::<LinkModels>(e)))
            })
            .collect();
        let mass: f64 = links.iter().map(|l| l.0).sum();
        let centre = links.iter().map(|l| l.0 * l.1).sum::<DVec3>() / mass;
        let to_root =
            world.get::<LinkState>(robot.root).map_or(glam::DQuat::IDENTITY, |s| s.rotation_f64().conjugate());
        let mut models: Vec<ForceModelId> =
            links.iter().flat_map(|l| l.3.map(|m| m.0.clone()).unwrap_or_default()).collect();
        models.sort_by_key(|m| m.index());
        models.dedup();
        models
            .into_iter()
            .map(|model| {
                let (force, moment) = links.iter().fold((DVec3::ZERO, DVec3::ZERO), |(f, m), l| {
                    let w = l.2.map(|w| w.of(model)).unwrap_or_default();
                    (f + w.force, m + w.torque + (l.1 - centre).cross(w.force))
                });
                (model, Wrench::new(to_root * force, to_root * moment))
            })
            .collect()
    }
}
