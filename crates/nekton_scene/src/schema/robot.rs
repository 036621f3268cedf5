//! One robot of the scene: its morphology builds the body, then the robot's own fields are read
//! around it (overrides, attached force models, pose, mount, gait, loads, metrics), and the whole
//! spec passes the engine's validator, its errors located in the file.

use super::file::{ControlEntry, OverrideEntry, RobotEntry};
use crate::attach::AttachEntry;
use crate::checker::{Checker, vec3};
use crate::context::PluginContext;
use crate::error::{Location, SceneError};
use crate::gait::GaitParser;
use crate::located::SceneSource;
use crate::morphology::{BodyMount, RobotBody};
use crate::reference::PublishedSpeed;
use crate::registry::Registry;
use crate::spec_errors::{RobotSource, locate};
use crate::specs::{MountSpec, drag_laws};
use glam::DVec3;
use nekton_core::{Control, DeploymentSpec, Gait, JointKind, LoadSpec, MetricSpec, Mount, RobotSpec, Water};
use ron::value::RawValue;

/// What reading a robot needs of the rest of the scene.
pub(super) struct SceneContext<'s> {
    pub source: &'s SceneSource,
    pub registry: &'s Registry,
    pub water: Water,
    /// The time step, s.
    pub dt: f64,
}

/// A robot as read: its spec, the published speed its summary is shown against, and its
/// warnings (values that have no effect where they are), located.
pub(super) struct ReadRobot {
    pub spec: RobotSpec,
    pub reference: Option<PublishedSpeed>,
    pub warnings: Vec<SceneError>,
    /// What the morphology built each part from (its [`RobotBody::origins`]).
    pub origins: Vec<String>,
}

/// The robot written in `raw`, checked against the robots read before it (name, location).
pub(super) fn read(
    raw: &RawValue,
    scene: &SceneContext<'_>,
    earlier: &nekton_core::rules::RobotNames<Location>,
) -> Result<ReadRobot, SceneError> {
    let source = scene.source;
    let entry: RobotEntry<'_> = source.parse(raw)?;
    let path = format!("robots[{}]", entry.name);
    let c = Checker::new(source, raw, path.clone());
    if entry.name.trim().is_empty() {
        return Err(c.error("name", "expected a non-empty robot name"));
    }
    if let Some(at) = earlier.same(&entry.name) {
        return Err(c.error("name", format!("a robot named `{}` is already defined at {at}", entry.name)));
    }
    if let Some((other, at, why)) = earlier.collision(&entry.name) {
        return Err(c.error("name", format!("{why}: rename one (robot `{other}` is defined at {at})")));
    }
    let registry = scene.registry;
    let Some(morphology) = registry.get(&entry.morphology) else {
        return Err(c.error(
            "morphology",
            format!("unknown morphology `{}`; registered: {}", entry.morphology, registry.names().join(", ")),
        ));
    };
    let ctx = PluginContext { source, robot: &entry.name, path: format!("{path}.params"), water: scene.water };
    let mut body = morphology.build(entry.params, &ctx)?;
    apply_overrides(&mut body, &entry.overrides, &c, scene.water.density)?;
    attach_models(&mut body, &entry.attach, &c, scene)?;
    let mount = read_robot_mount(&entry, &body, &c, morphology.name())?;
    let pose = entry.pose.check(&c)?;
    let (gait, deployment, gait_warnings) = match entry.gait {
        Some(raw_gait) => read_gait(raw_gait, &body, &c, scene)?,
        None => (None, None, Vec::new()),
    };
    let spec = RobotSpec {
        name: entry.name.clone(),
        morphology: entry.morphology.clone(),
        position: pose.position,
        rotation: pose.rotation,
        velocity: pose.velocity,
        mount: mount.mount,
        mount_armature: mount.armature,
        mount_anchor: mount.anchor,
        links: body.links.clone(),
        joints: body.joints.clone(),
        gait,
        control: match entry.control {
            ControlEntry::Pd => Control::Pd,
            ControlEntry::ComputedTorque => Control::ComputedTorque,
        },
        loads: read_loads(&entry, &body, &c)?,
        metrics: match entry.metrics {
            Some(m) => {
                if let Some(period) = m.period {
                    c.rule("metrics.period", nekton_core::rules::period_in_steps(period, scene.dt))?;
                }
                Some(MetricSpec { settling: m.settling, period: m.period, tail_beat: m.tail_beat })
            }
            None => None,
        },
        deployment,
        start: nekton_core::StartMotion::default(),
    };
    let robot = RobotSource { source, entry: raw, path: &path, params: entry.params };
    if let Err(errors) = spec.validate() {
        return Err(SceneError::from_all(errors.iter().map(|e| locate(e, &robot, &body)).collect()));
    }
    let mut warnings = gait_warnings;
    warnings.extend(body.warnings.iter().map(|w| c.error("params", w.clone())));
    warnings.extend(spec.warnings().iter().map(|w| locate(w, &robot, &body)));
    let reference = entry.reference.as_ref().map(|r| r.check(&c)).transpose()?;
    Ok(ReadRobot { spec, reference, warnings, origins: body.origins })
}

/// The links' names, for errors that name one that is not there.
fn known_links(body: &RobotBody) -> String {
    body.links.iter().map(|l| format!("`{}`", l.name)).collect::<Vec<_>>().join(", ")
}

/// Replaces the coefficients of the links the overrides name.
fn apply_overrides(
    body: &mut RobotBody,
    overrides: &[OverrideEntry],
    c: &Checker<'_>,
    density: f64,
) -> Result<(), SceneError> {
    for (i, o) in overrides.iter().enumerate() {
        let key = format!("overrides[{i}]");
        let Some(index) = body.link_index(&o.link) else {
            return Err(c.error(&key, format!("no link named `{}`; the links are {}", o.link, known_links(body))));
        };
        let oc = Checker::new(c.source, c.raw, format!("{}.{key}", c.path));
        let link = &mut body.links[index];
        if let Some(drag) = &o.drag {
            link.drag = drag_laws(drag, &oc, &link.shape, density)?;
        }
        if let Some(added) = &o.added_mass {
            (link.added_mass, link.added_mass_basis) =
                added.build(&oc, &link.shape, density, link.mass, link.inertia)?;
        }
        if let Some(implicit) = o.implicit_drag {
            link.implicit_drag = implicit;
        }
    }
    Ok(())
}

/// Puts the plugins' force models the `attach` entries name on their links.
fn attach_models(
    body: &mut RobotBody,
    entries: &[AttachEntry<'_>],
    c: &Checker<'_>,
    scene: &SceneContext<'_>,
) -> Result<(), SceneError> {
    for (i, entry) in entries.iter().enumerate() {
        let key = format!("attach[{i}]");
        let Some(attachment) = scene.registry.attachment(&entry.model) else {
            let known = scene.registry.attachable_models();
            let known = if known.is_empty() { "none".to_owned() } else { known.join(", ") };
            return Err(c.error(
                &key,
                format!(
                    "no force model `{}` to attach; registered: {known} (a plugin's model needs a binary that adds \
                     the plugin, as examples/lab's `lab` does)",
                    entry.model
                ),
            ));
        };
        if entry.links.is_empty() {
            return Err(c.error(&key, "expected at least one link to attach the model to"));
        }
        let ctx = PluginContext {
            source: scene.source,
            robot: &c.path,
            path: format!("{}.{key}.params", c.path),
            water: scene.water,
        };
        for name in &entry.links {
            let Some(index) = body.link_index(name) else {
                return Err(c.error(&key, format!("no link named `{name}`; the links are {}", known_links(body))));
            };
            let force = attachment.attach(entry.params, &body.links[index], &ctx)?;
            body.links[index].extra_forces.push(force);
        }
    }
    Ok(())
}

/// The robot's mount: the morphology's, when it read one (and then the scene may not set it), or
/// the scene's `mount`, `mount_armature` and `mount_anchor` (free, none, the centre of mass by
/// default).
fn read_robot_mount(
    entry: &RobotEntry<'_>,
    body: &RobotBody,
    c: &Checker<'_>,
    morphology: &str,
) -> Result<BodyMount, SceneError> {
    if let Some(mount) = &body.mount {
        for (field, given) in [
            ("mount", entry.mount.is_some()),
            ("mount_armature", entry.mount_armature.is_some()),
            ("mount_anchor", entry.mount_anchor.is_some()),
        ] {
            if given {
                return Err(c.error(
                    field,
                    format!("the `{morphology}` morphology sets the mount from its input (`nekton inspect` shows it): remove `{field}`"),
                ));
            }
        }
        return Ok(mount.clone());
    }
    Ok(BodyMount {
        mount: read_mount(entry.mount.unwrap_or_default(), c)?,
        armature: entry.mount_armature.clone().unwrap_or_default(),
        anchor: entry.mount_anchor.map_or(DVec3::ZERO, vec3),
    })
}

fn read_mount(mount: MountSpec, c: &Checker<'_>) -> Result<Mount, SceneError> {
    Ok(match mount {
        MountSpec::Free => Mount::Free,
        MountSpec::Fixed => Mount::Fixed,
        MountSpec::Planar => Mount::Planar,
        MountSpec::Hinge { axis, anchor } => Mount::Hinge { axis: c.unit_vec("mount", axis)?, anchor: vec3(anchor) },
        MountSpec::Prescribed { speed, wave } => Mount::Prescribed { speed, wave: wave.check(c, "mount.wave")? },
        MountSpec::Towed { speed, wave } => {
            Mount::Towed { speed, wave: wave.map(|w| w.check(c, "mount.wave")).transpose()? }
        }
    })
}

/// A robot's gait as read: the gait, the deployment of a switch's links, the gait's warnings.
type ReadGait = (Option<Gait>, Option<DeploymentSpec>, Vec<SceneError>);

/// The gait, with the deployment of a switch's links and the gait's warnings; checked against
/// the robot's driven joints.
fn read_gait(
    raw: &RawValue,
    body: &RobotBody,
    c: &Checker<'_>,
    scene: &SceneContext<'_>,
) -> Result<ReadGait, SceneError> {
    // The driven joints, in order, as the spawner will name them (a two-axis joint `j` becomes
    // `j.1` and `j.2`).
    let driven: Vec<String> = body
        .joints
        .iter()
        .filter(|j| j.servo.is_some())
        .flat_map(|j| match j.kind {
            JointKind::TwoAxis { .. } => vec![format!("{}.1", j.name), format!("{}.2", j.name)],
            _ => vec![j.name.clone()],
        })
        .collect();
    let parser = GaitParser { source: scene.source, driven: &driven, plugins: scene.registry.gaits(), dt: scene.dt };
    let parsed = parser.parse(raw, format!("{}.gait", c.path))?;
    let servos = body.joints.iter().filter(|j| j.servo.is_some()).count();
    if servos == 0 {
        return Err(c.error("gait", "the gait has no joint to drive: no joint of this robot has a servo"));
    }
    if let Some(named) = parsed.named_joints
        && named > servos
    {
        return Err(
            c.error("gait", format!("the gait names {named} joints, but the robot has {servos} servoed joints"))
        );
    }
    let deployment = match parsed.deployment {
        Some((deploy, retract, at, blend)) => {
            let index = |name: &String| {
                body.link_index(name).ok_or_else(|| {
                    c.error("gait", format!("the gait deploys or retracts `{name}`, which is no link of this robot"))
                })
            };
            Some(DeploymentSpec {
                deploy: deploy.iter().map(index).collect::<Result<_, _>>()?,
                retract: retract.iter().map(index).collect::<Result<_, _>>()?,
                at,
                blend,
            })
        }
        None => None,
    };
    if let Some(period) = parsed.gait.shortest_period() {
        c.rule("gait", nekton_core::rules::period_in_steps(period, scene.dt))?;
    }
    Ok((Some(parsed.gait), deployment, parsed.warnings))
}

fn read_loads(entry: &RobotEntry<'_>, body: &RobotBody, c: &Checker<'_>) -> Result<Vec<LoadSpec>, SceneError> {
    entry
        .loads
        .iter()
        .enumerate()
        .map(|(i, load)| {
            let link = body
                .link_index(&load.link)
                .ok_or_else(|| c.error(&format!("loads[{i}]"), format!("no link named `{}`", load.link)))?;
            Ok(LoadSpec {
                link,
                force: vec3(load.force),
                torque: vec3(load.torque),
                start: load.start,
                end: load.end.unwrap_or(f64::INFINITY),
            })
        })
        .collect()
}
