//! [`RobotSpec::validate`]: every rule of [`rules`] applied to a whole robot.

use super::{Problem, SpecError, SpecPlace, rules};
use crate::components::JointKind;
use crate::components::TorqueMotor;
use crate::forces::DragLaw;
use crate::spawn::{Control, JointSpec, LinkSpec, Mount, RobotSpec, StartMotion};
use glam::DVec3;
use nekton_hydro::{AddedMassForm, AddedMassMatrices};
use std::collections::HashMap;

/// The errors found so far.
struct Report<'a> {
    robot: &'a str,
    errors: Vec<SpecError>,
}

impl Report<'_> {
    fn add(&mut self, place: &SpecPlace, field: impl Into<String>, problem: Problem) {
        self.errors.push(SpecError {
            robot: self.robot.to_owned(),
            place: place.clone(),
            field: field.into(),
            problem,
        });
    }

    fn check<T>(&mut self, place: &SpecPlace, field: &str, result: Result<T, Problem>) {
        if let Err(problem) = result {
            self.add(place, field, problem);
        }
    }
}

fn link_place(spec: &RobotSpec, index: usize) -> SpecPlace {
    SpecPlace::Link { index, name: spec.links[index].name.clone() }
}

fn joint_place(spec: &RobotSpec, index: usize) -> SpecPlace {
    SpecPlace::Joint { index, name: spec.joints[index].name.clone() }
}

fn kind_name(kind: &JointKind) -> &'static str {
    match kind {
        JointKind::Revolute { .. } => "revolute",
        JointKind::Spherical => "spherical",
        JointKind::Fixed => "fixed",
        JointKind::Planar => "planar",
        JointKind::TwoAxis { .. } => "two-axis",
    }
}

impl RobotSpec {
    /// Checks the whole spec and returns every error found (the links' and joints' values first,
    /// then the tree, the names, the mount, loads, deployment and metrics). A spec that passes
    /// cannot panic or hang the engine.
    ///
    /// # Errors
    /// Every [`SpecError`] found, in that order.
    pub fn validate(&self) -> Result<(), Vec<SpecError>> {
        let mut report = Report { robot: &self.name, errors: Vec::new() };
        self.check_robot(&mut report);
        for index in 0..self.links.len() {
            check_link(&self.links[index], &link_place(self, index), &mut report);
        }
        let mut indices_valid = true;
        for index in 0..self.joints.len() {
            indices_valid &= self.check_joint(index, &mut report);
        }
        if indices_valid && !self.links.is_empty() {
            self.check_tree(&mut report);
        }
        self.check_names(&mut report);
        self.check_mount(&mut report);
        self.check_start(&mut report);
        self.check_loads(&mut report);
        self.check_deployment(&mut report);
        if let Some(m) = &self.metrics {
            report.check(&SpecPlace::Metrics, "settling", rules::non_negative(m.settling));
            if let Some(period) = m.period {
                report.check(&SpecPlace::Metrics, "period", rules::positive(period));
            }
        }
        if report.errors.is_empty() { Ok(()) } else { Err(report.errors) }
    }

    /// What the spec gives that has no effect where it is: each a [`SpecError`] whose problem is
    /// [`Problem::NoEffect`], for the scene to print as a warning (and `--deny-warnings` to
    /// refuse). A spec that does not validate may have more.
    #[must_use]
    pub fn warnings(&self) -> Vec<SpecError> {
        let mut report = Report { robot: &self.name, errors: Vec::new() };
        let no_effect = |because| Problem::NoEffect { because };
        for (index, link) in self.links.iter().enumerate() {
            let place = link_place(self, index);
            if link.volume == 0.0 && link.buoyancy_offset != DVec3::ZERO {
                report.add(&place, "buoyancy_offset", no_effect("the link displaces no volume, so it has no buoyancy"));
            }
            if link.implicit_drag && link.drag.is_empty() {
                report.add(&place, "implicit_drag", no_effect("the link has no drag law for it to act on"));
            }
            let deploys =
                self.deployment.as_ref().is_some_and(|d| d.deploy.contains(&index) || d.retract.contains(&index));
            if link.retracted_added_mass.is_some() && !deploys {
                report.add(&place, "retracted_added_mass", no_effect("no gait deploys or retracts this link"));
            }
        }
        if let Mount::Prescribed { .. } = self.mount {
            for index in 0..self.loads.len() {
                let because = "the robot's motion is prescribed: forces on it are measured, never applied";
                report.add(&SpecPlace::Load { index }, "force", no_effect(because));
            }
            for (index, joint) in self.joints.iter().enumerate() {
                if joint.servo.is_some() {
                    let because = "the robot's motion is prescribed: its joints only lay it out";
                    report.add(&joint_place(self, index), "servo", no_effect(because));
                }
            }
        }
        report.errors
    }

    /// How many links the robot has once its two-axis joints are expanded (each adds an
    /// intermediate link).
    #[must_use]
    pub fn expanded_links(&self) -> usize {
        self.links.len() + self.joints.iter().filter(|j| matches!(j.kind, JointKind::TwoAxis { .. })).count()
    }

    fn check_robot(&self, report: &mut Report<'_>) {
        let place = SpecPlace::Robot;
        report.check(&place, "name", rules::name(&self.name));
        if self.links.is_empty() {
            report.add(&place, "links", Problem::NoLinks);
        } else {
            report.check(&place, "links", rules::count(self.expanded_links(), 1, rules::MAX_LINKS, "links"));
        }
        report.check(&place, "position", rules::coordinate(self.position));
        report.check(&place, "velocity", rules::bounded_vector(self.velocity, rules::MAX_SPEED, "m/s"));
        if self.velocity != DVec3::ZERO && !matches!(self.mount, Mount::Free) {
            report.add(&place, "velocity", Problem::VelocityOnAMount);
        }
        if matches!(self.mount, Mount::Free)
            && self.links.len() == 1
            && self.links[0].added_mass_form == AddedMassForm::Acceleration
        {
            report.add(&link_place(self, 0), "added_mass_form", Problem::AccelerationFormOnAFreeBody);
        }
        let q = self.rotation;
        if !(q.is_finite() && (q.length() - 1.0).abs() < 1e-9) {
            report.add(&place, "rotation", Problem::NotUnitRotation);
        }
        if self.control == Control::ComputedTorque {
            let because = match self.mount {
                Mount::Prescribed { .. } => Some("this robot's motion is prescribed"),
                Mount::Towed { wave: Some(_), .. } => Some("this robot's towing rig drives its joints with its wave"),
                _ if self.joints.iter().all(|j| j.servo.is_none()) => Some("this robot has no servo"),
                _ if self.joints.iter().any(|j| j.motor.is_some()) => {
                    Some("a torque motor drives one of its joints (its torque is the gait's, not a PD's)")
                }
                _ => None,
            };
            if let Some(because) = because {
                report.add(&place, "control", Problem::ComputedTorqueCannot { because });
            }
        }
    }

    /// The joint's own values; whether its link indices are in range.
    fn check_joint(&self, index: usize, report: &mut Report<'_>) -> bool {
        let joint: &JointSpec = &self.joints[index];
        let place = joint_place(self, index);
        report.check(&place, "name", rules::name(&joint.name));
        let count = self.links.len();
        let mut valid = true;
        for (field, link) in [("parent", joint.parent), ("child", joint.child)] {
            if link >= count {
                report.add(&place, field, Problem::NoSuchLink { index: link, count });
                valid = false;
            }
        }
        if valid && joint.parent == joint.child {
            report.add(&place, "child", Problem::SelfJoint);
        }
        match joint.kind {
            JointKind::Revolute { axis } => report.check(&place, "kind", rules::axis(axis)),
            JointKind::TwoAxis { first, second } => match (rules::axis(first), rules::axis(second)) {
                (Ok(a), Ok(b)) if a.cross(b).length() < 1e-6 => report.add(&place, "kind", Problem::ParallelAxes),
                (a, b) => {
                    report.check(&place, "kind", a);
                    report.check(&place, "kind", b);
                }
            },
            _ => {}
        }
        report.check(&place, "parent_anchor", rules::coordinate(joint.parent_anchor));
        report.check(&place, "child_anchor", rules::coordinate(joint.child_anchor));
        if let Some([lower, upper]) = joint.range {
            if !matches!(joint.kind, JointKind::Revolute { .. }) {
                report.add(&place, "range", Problem::RangeNeedsRevolute { kind: kind_name(&joint.kind) });
            }
            report.check(&place, "range", rules::joint_range(lower, upper, std::f64::consts::PI, "rad"));
        }
        if let Some(motor) = &joint.motor {
            check_motor(motor, joint, &place, report);
        }
        if let Some(servo) = &joint.servo {
            if !matches!(joint.kind, JointKind::Revolute { .. } | JointKind::TwoAxis { .. }) {
                report.add(&place, "servo", Problem::ServoNeedsRevolute { kind: kind_name(&joint.kind) });
            }
            if let Err((field, problem)) = rules::servo(servo) {
                report.add(&place, format!("servo.{field}"), problem);
            }
        }
        valid
    }

    /// Link 0 is the root; every other link hangs from exactly one joint and is reached from the
    /// root (with in-range indices, this also rules out loops).
    fn check_tree(&self, report: &mut Report<'_>) {
        let root = &self.links[0].name;
        let mut parent_joint: Vec<Option<usize>> = vec![None; self.links.len()];
        for (j, joint) in self.joints.iter().enumerate() {
            if joint.child == 0 {
                report.add(&joint_place(self, j), "child", Problem::RootAsChild { root: root.clone() });
            } else if let Some(other) = parent_joint[joint.child] {
                let problem = Problem::TwoParents {
                    link: self.links[joint.child].name.clone(),
                    other: self.joints[other].name.clone(),
                };
                report.add(&joint_place(self, j), "child", problem);
            } else {
                parent_joint[joint.child] = Some(j);
            }
        }
        let mut reached = vec![false; self.links.len()];
        reached[0] = true;
        let mut changed = true;
        while changed {
            changed = false;
            for joint in &self.joints {
                if reached[joint.parent] && !reached[joint.child] && parent_joint[joint.child].is_some() {
                    reached[joint.child] = true;
                    changed = true;
                }
            }
        }
        for (index, reached) in reached.iter().enumerate() {
            if !reached {
                let problem = Problem::NotConnected { link: self.links[index].name.clone(), root: root.clone() };
                report.add(&link_place(self, index), "name", problem);
            }
        }
    }

    /// Link names and joint names are unique, the names two-axis joints expand into included,
    /// and `mount` is left to the mount joint of a mounted robot.
    fn check_names(&self, report: &mut Report<'_>) {
        let mut links: HashMap<&str, String> = HashMap::new();
        let mut joints: HashMap<String, String> = HashMap::new();
        if matches!(self.mount, Mount::Hinge { .. } | Mount::Planar | Mount::Towed { .. }) {
            joints.insert("mount".to_owned(), "the mount joint of a mounted robot".to_owned());
        }
        for (index, link) in self.links.iter().enumerate() {
            if let Some(first) = links.get(link.name.as_str()) {
                let problem = Problem::DuplicateName { name: link.name.clone(), first: first.clone() };
                report.add(&link_place(self, index), "name", problem);
            } else {
                links.insert(&link.name, format!("link {index}"));
            }
        }
        let mut taken_links: HashMap<String, String> = HashMap::new();
        for (index, joint) in self.joints.iter().enumerate() {
            let expanded: Vec<String> = match joint.kind {
                JointKind::TwoAxis { .. } => vec![format!("{}.1", joint.name), format!("{}.2", joint.name)],
                _ => vec![joint.name.clone()],
            };
            for name in expanded {
                if let Some(first) = joints.get(&name) {
                    let problem = Problem::DuplicateName { name, first: first.clone() };
                    report.add(&joint_place(self, index), "name", problem);
                } else {
                    joints.insert(name, format!("joint {index}"));
                }
            }
            if let JointKind::TwoAxis { .. } = joint.kind {
                let stage = format!("{}.stage", joint.name);
                let first = links.get(stage.as_str()).cloned().or_else(|| taken_links.get(&stage).cloned());
                match first {
                    Some(first) => {
                        report.add(&joint_place(self, index), "name", Problem::DuplicateName { name: stage, first })
                    }
                    None => {
                        taken_links.insert(stage, format!("the intermediate link of joint {index}"));
                    }
                }
            }
        }
    }

    /// The start motion's joints are revolute joints of this robot, each angle inside the
    /// joint's range (or half a turn) and each rate bounded; planar rates only on a planar robot.
    fn check_start(&self, report: &mut Report<'_>) {
        if matches!(self.mount, Mount::Prescribed { .. } | Mount::Towed { .. }) && self.start != StartMotion::default()
        {
            let mount = if matches!(self.mount, Mount::Towed { .. }) { "towing rig" } else { "prescribed motion" };
            report.add(&SpecPlace::Robot, "start", Problem::StartOnRig { mount });
        }
        for (name, angle, rate) in &self.start.joints {
            let Some(index) = self.joints.iter().position(|j| &j.name == name) else {
                report.add(&SpecPlace::Robot, "start.joints", Problem::NoSuchJoint { name: name.clone() });
                continue;
            };
            let place = joint_place(self, index);
            let joint = &self.joints[index];
            if !matches!(joint.kind, JointKind::Revolute { .. }) {
                report.add(&place, "start", Problem::RangeNeedsRevolute { kind: kind_name(&joint.kind) });
            }
            let [lower, upper] = joint.range.unwrap_or([-std::f64::consts::PI, std::f64::consts::PI]);
            if !(angle.is_finite() && (lower..=upper).contains(angle)) {
                report.add(&place, "start", Problem::OutOfRange { value: *angle, min: lower, max: upper, unit: "rad" });
            }
            report.check(&place, "start", rules::bounded(*rate, rules::MAX_JOINT_SPEED, "rad/s"));
        }
        if self.start.planar != DVec3::ZERO && !matches!(self.mount, Mount::Planar) {
            report.add(&SpecPlace::Robot, "start.planar", Problem::PlanarStartNeedsPlanarMount);
        }
        let planar = self.start.planar;
        report.check(
            &SpecPlace::Robot,
            "start.planar",
            rules::bounded_vector(DVec3::new(planar.x, planar.y, 0.0), rules::MAX_SPEED, "m/s"),
        );
        report.check(&SpecPlace::Robot, "start.planar", rules::bounded(planar.z, rules::MAX_JOINT_SPEED, "rad/s"));
    }

    fn check_mount(&self, report: &mut Report<'_>) {
        let place = SpecPlace::Mount;
        if self.mount_anchor != DVec3::ZERO && !matches!(self.mount, Mount::Planar) {
            report.add(&SpecPlace::Robot, "mount_anchor", Problem::AnchorNeedsPlanarMount);
        }
        report.check(&SpecPlace::Robot, "mount_anchor", rules::coordinate(self.mount_anchor));
        if !self.mount_armature.is_empty() {
            let (count, mount) = match self.mount {
                Mount::Planar => (3, "a planar mount (x, y, yaw)"),
                Mount::Hinge { .. } => (1, "a hinge mount"),
                _ => (0, "this mount (only a planar or a hinge mount takes one)"),
            };
            if self.mount_armature.len() == count {
                for (i, &armature) in self.mount_armature.iter().enumerate() {
                    let unit = if matches!(self.mount, Mount::Planar) && i < 2 { "kg" } else { "kg m^2" };
                    report.check(
                        &SpecPlace::Robot,
                        &format!("mount_armature[{i}]"),
                        rules::bounded_non_negative(armature, rules::MAX_INERTIA, unit),
                    );
                }
            } else {
                let problem = Problem::MountArmature { count, mount, given: self.mount_armature.len() };
                report.add(&SpecPlace::Robot, "mount_armature", problem);
            }
        }
        match &self.mount {
            Mount::Hinge { axis, anchor } => {
                report.check(&place, "axis", rules::axis(*axis));
                report.check(&place, "anchor", rules::coordinate(*anchor));
            }
            Mount::Prescribed { speed, wave } => {
                report.check(&place, "speed", rules::bounded(*speed, rules::MAX_SPEED, "m/s"));
                if let Err((field, problem)) = rules::wave(wave) {
                    report.add(&place, format!("wave.{field}"), problem);
                }
                if self.gait.is_some() {
                    report.add(&SpecPlace::Robot, "gait", Problem::GaitWithMotion { mount: "prescribed motion" });
                }
            }
            Mount::Towed { speed, wave } => {
                report.check(&place, "speed", rules::bounded(*speed, rules::MAX_SPEED, "m/s"));
                if let Some(wave) = wave {
                    if let Err((field, problem)) = rules::wave(wave) {
                        report.add(&place, format!("wave.{field}"), problem);
                    }
                    if self.gait.is_some() {
                        report.add(&SpecPlace::Robot, "gait", Problem::GaitWithMotion { mount: "towing rig's wave" });
                    }
                    self.check_wave_joints(report);
                }
            }
            Mount::Free | Mount::Fixed | Mount::Planar => {}
        }
    }

    /// Every joint of a robot towed with a wave can follow it: a servo on a revolute joint whose
    /// axis is the robot's up axis (the links' z axes at rest, where every joint is at zero).
    fn check_wave_joints(&self, report: &mut Report<'_>) {
        for (index, joint) in self.joints.iter().enumerate() {
            let lacks = match joint.kind {
                JointKind::Revolute { axis } if axis.length() > 0.0 => {
                    let along_up = axis.normalize().cross(DVec3::Z).length() < 1e-9;
                    if !along_up {
                        Some(("kind", "turns about another axis"))
                    } else if joint.servo.is_none() {
                        Some(("servo", "has none"))
                    } else if joint.motor.is_some() {
                        Some(("motor", "is driven by a torque motor"))
                    } else {
                        None
                    }
                }
                JointKind::Revolute { .. } => None,
                _ => Some(("kind", "is not revolute")),
            };
            if let Some((field, lacks)) = lacks {
                report.add(&joint_place(self, index), field, Problem::NotDrivenByTheWave { lacks });
            }
        }
    }

    fn check_loads(&self, report: &mut Report<'_>) {
        for (index, load) in self.loads.iter().enumerate() {
            let place = SpecPlace::Load { index };
            if load.link >= self.links.len() {
                report.add(&place, "link", Problem::NoSuchLink { index: load.link, count: self.links.len() });
            }
            report.check(&place, "force", rules::bounded_vector(load.force, rules::MAX_LOAD, "N"));
            report.check(&place, "torque", rules::bounded_vector(load.torque, rules::MAX_LOAD, "N m"));
            report.check(&place, "start", rules::finite(load.start));
            if load.end.is_nan() || load.end == f64::NEG_INFINITY {
                report.add(&place, "end", Problem::NotFinite(load.end));
            } else if load.start.is_finite() && load.end < load.start {
                report.add(&place, "end", Problem::Unordered { start: load.start, end: load.end });
            }
        }
    }

    fn check_deployment(&self, report: &mut Report<'_>) {
        let Some(d) = &self.deployment else { return };
        let place = SpecPlace::Deployment;
        for (field, links) in [("deploy", &d.deploy), ("retract", &d.retract)] {
            for &link in links {
                match self.links.get(link) {
                    None => report.add(&place, field, Problem::NoSuchLink { index: link, count: self.links.len() }),
                    Some(l) if l.retracted_added_mass.is_none() => {
                        report.add(&place, field, Problem::NoRetractedAddedMass { link: l.name.clone() });
                    }
                    Some(_) => {}
                }
            }
        }
        report.check(&place, "at", rules::non_negative(d.at));
        report.check(&place, "blend", rules::non_negative(d.blend));
    }
}

/// An added mass's matrices: non-negative and bounded diagonals, a bounded coupling.
fn check_added_mass(added: &AddedMassMatrices, place: &SpecPlace, field: &str, report: &mut Report<'_>) {
    report.check(place, field, rules::bounded_non_negative_vector(added.translational, rules::MAX_MASS, "kg"));
    report.check(place, field, rules::bounded_non_negative_vector(added.rotational, rules::MAX_INERTIA, "kg m^2"));
    let coupling = added
        .coupling
        .to_cols_array()
        .into_iter()
        .try_for_each(|c| rules::bounded(c, rules::MAX_MASS * rules::MAX_COORDINATE, "kg m").map(|_| ()));
    report.check(place, field, coupling);
}

/// A torque motor: on a revolute joint with a servo of no stiffness, its gear positive and
/// bounded, its control range finite and ordered.
fn check_motor(motor: &TorqueMotor, joint: &JointSpec, place: &SpecPlace, report: &mut Report<'_>) {
    if !matches!(joint.kind, JointKind::Revolute { .. }) {
        report.add(place, "motor", Problem::MotorNeeds { needs: "a revolute joint" });
    }
    match joint.servo {
        None => report.add(place, "motor", Problem::MotorNeeds { needs: "a servo (of stiffness 0) for its limits" }),
        Some(servo) if servo.stiffness != 0.0 => {
            report.add(place, "servo.stiffness", Problem::MotorNeeds { needs: "a servo of stiffness 0" });
        }
        Some(_) => {}
    }
    report.check(place, "motor.gear", rules::bounded_positive(motor.gear, rules::MAX_GAIN, "N m"));
    let [lower, upper] = motor.control_range;
    let bound = rules::MAX_COEFFICIENT;
    if !(lower.is_finite() && upper.is_finite() && lower < upper && lower >= -bound && upper <= bound) {
        report.add(place, "motor.control_range", Problem::ControlRange { lower, upper, bound });
    }
}

/// One link's values.
fn check_link(link: &LinkSpec, place: &SpecPlace, report: &mut Report<'_>) {
    report.check(place, "name", rules::name(&link.name));
    if let Some(fin) = &link.fin {
        report.check(place, "fin.strips", rules::strips(fin.strips.len()));
        report.check(place, "fin.law", rules::fin_law(&fin.law));
    }
    if let Err((field, problem)) = rules::shape(&link.shape) {
        report.add(place, format!("shape.{field}"), problem);
    }
    let mass = rules::f32_positive(link.mass).and_then(|m| rules::bounded(m, rules::MAX_MASS, "kg"));
    let mass_ok = mass.is_ok();
    report.check(place, "mass", mass);
    // An inertia worked out from a bad mass is bad too: only the mass is reported then.
    if mass_ok {
        report.check(place, "inertia", rules::inertia(link.inertia));
    }
    report.check(place, "volume", rules::bounded_non_negative(link.volume, rules::MAX_VOLUME, "m^3"));
    report.check(place, "buoyancy_offset", rules::coordinate(link.buoyancy_offset));
    check_added_mass(&link.added_mass, place, "added_mass", report);
    if let Some((retracted, _)) = &link.retracted_added_mass {
        check_added_mass(retracted, place, "retracted_added_mass", report);
    }
    for (i, law) in link.drag.iter().enumerate() {
        report.check(place, &format!("drag[{i}]"), drag_law(law));
    }
    if let Some(m) = link.trailing_edge {
        report.check(place, "trailing_edge", rules::bounded_positive(m, rules::MAX_PER_METRE, "kg/m"));
    }
    if let Some(fin) = &link.fin {
        let unit = |v: DVec3| v.is_finite() && (v.length() - 1.0).abs() < 1e-9;
        if !(unit(fin.normal) && unit(fin.span_axis)) {
            report.add(place, "fin", Problem::ZeroAxis(if unit(fin.normal) { fin.span_axis } else { fin.normal }));
        } else if fin.normal.dot(fin.span_axis).abs() > 1e-6 {
            report.add(place, "fin", Problem::NotPerpendicular);
        }
        let strips_valid = fin.strips.iter().all(|s| s.centre.is_finite() && s.area > 0.0 && s.width > 0.0)
            && fin.strips.iter().any(|s| s.area.is_finite());
        if fin.strips.is_empty() || !strips_valid {
            report.add(place, "fin", Problem::EmptyFin);
        }
    }
    if let Some(fluid) = &link.fluid {
        report.check(place, "fluid", rules::f32_positive_vector(fluid.semi_axes()));
        for value in [fluid.blunt, fluid.slender, fluid.angular] {
            report.check(place, "fluid", rules::bounded_non_negative(value, rules::MAX_COEFFICIENT, ""));
        }
        for value in [fluid.kutta, fluid.magnus] {
            report.check(place, "fluid", rules::bounded(value, rules::MAX_COEFFICIENT, ""));
        }
    }
}

/// One drag law's factors: each from 0 to [`rules::MAX_PER_METRE`] (kg/m; the angular factors,
/// kg m^2, to [`rules::MAX_INERTIA`]; a linear skin-friction factor, kg/s, to the per-metre bound
/// times 1 m/s), strip centres within reach.
fn drag_law(law: &DragLaw) -> Result<(), Problem> {
    let per_metre = |v: f64| rules::bounded_non_negative(v, rules::MAX_PER_METRE, "kg/m").map(|_| ());
    let angular = |v: f64| rules::bounded_non_negative(v, rules::MAX_INERTIA, "kg m^2").map(|_| ());
    match law {
        DragLaw::Quadratic(q) => {
            rules::bounded_non_negative_vector(q.linear, rules::MAX_PER_METRE, "kg/m")?;
            rules::bounded_non_negative_vector(q.angular, rules::MAX_INERTIA, "kg m^2").map(|_| ())
        }
        DragLaw::Slender(s) => {
            per_metre(s.tangential)?;
            rules::bounded_non_negative(s.tangential_linear, rules::MAX_PER_METRE, "kg/s")?;
            per_metre(s.normal.0)?;
            per_metre(s.normal.1)?;
            angular(s.spin.0)?;
            angular(s.spin.1)
        }
        DragLaw::Strips(strips) => rules::count(strips.len(), 1, rules::MAX_TABLE_ROWS, "drag strips").and_then(|_| {
            strips.iter().try_for_each(|s| {
                rules::coordinate(s.centre)?;
                rules::bounded_non_negative_vector(s.coefficients, rules::MAX_PER_METRE, "kg/m").map(|_| ())
            })
        }),
        DragLaw::Stokes(radius) => rules::bounded_positive(*radius, rules::MAX_COORDINATE, "m").map(|_| ()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spawn::{JointSpec, LinkSpec, LoadSpec, RobotSpec};
    use glam::DQuat;
    use nekton_gait::PdGains;
    use nekton_hydro::Shape;

    fn link(name: &str) -> LinkSpec {
        LinkSpec::new(name, Shape::Sphere { radius: 0.01 }, 0.01)
    }

    fn hinge(name: &str, parent: usize, child: usize) -> JointSpec {
        JointSpec {
            name: name.to_owned(),
            parent,
            child,
            kind: JointKind::Revolute { axis: DVec3::Z },
            parent_anchor: DVec3::new(-0.01, 0.0, 0.0),
            child_anchor: DVec3::new(0.01, 0.0, 0.0),
            servo: None,
            range: None,
            motor: None,
        }
    }

    /// A three-link chain a - b - c.
    fn chain() -> RobotSpec {
        RobotSpec {
            name: "r".to_owned(),
            morphology: "test".to_owned(),
            position: DVec3::new(0.0, 0.0, 0.5),
            rotation: DQuat::IDENTITY,
            velocity: DVec3::ZERO,
            mount: Mount::Free,
            mount_armature: Vec::new(),
            mount_anchor: DVec3::ZERO,
            start: crate::StartMotion::default(),
            links: vec![link("a"), link("b"), link("c")],
            joints: vec![hinge("j1", 0, 1), hinge("j2", 1, 2)],
            gait: None,
            control: crate::Control::Pd,
            loads: Vec::new(),
            metrics: None,
            deployment: None,
        }
    }

    /// The (place, field, problem) of every error.
    fn errors(spec: &RobotSpec) -> Vec<(SpecPlace, String, Problem)> {
        spec.validate().err().unwrap_or_default().into_iter().map(|e| (e.place, e.field, e.problem)).collect()
    }

    fn joint(index: usize, name: &str) -> SpecPlace {
        SpecPlace::Joint { index, name: name.to_owned() }
    }

    #[test]
    fn a_chain_is_a_tree_rooted_at_link_0() {
        assert_eq!(errors(&chain()), []);
    }

    #[test]
    fn the_root_cannot_hang_from_a_joint() {
        let mut spec = chain();
        spec.joints[1] = hinge("j2", 2, 0);
        let found = errors(&spec);
        assert_eq!(found[0], (joint(1, "j2"), "child".to_owned(), Problem::RootAsChild { root: "a".to_owned() }));
        // c then hangs from nothing.
        assert_eq!(
            found[1],
            (
                SpecPlace::Link { index: 2, name: "c".to_owned() },
                "name".to_owned(),
                Problem::NotConnected { link: "c".to_owned(), root: "a".to_owned() }
            )
        );
    }

    #[test]
    fn a_link_has_one_parent_and_indices_are_in_range() {
        let mut spec = chain();
        spec.joints[1] = hinge("j2", 0, 1);
        assert_eq!(
            errors(&spec)[0],
            (joint(1, "j2"), "child".to_owned(), Problem::TwoParents { link: "b".to_owned(), other: "j1".to_owned() })
        );
        spec.joints[1] = hinge("j2", 1, 7);
        assert_eq!(errors(&spec), [(joint(1, "j2"), "child".to_owned(), Problem::NoSuchLink { index: 7, count: 3 })]);
        spec.joints[1] = hinge("j2", 1, 1);
        assert_eq!(errors(&spec)[0], (joint(1, "j2"), "child".to_owned(), Problem::SelfJoint));
    }

    #[test]
    fn a_loop_leaves_its_links_unreached() {
        // b -> c and c -> b: each has one parent, but neither reaches the root.
        let mut spec = chain();
        spec.joints = vec![hinge("j1", 1, 2), hinge("j2", 2, 1)];
        let unreached: Vec<String> = errors(&spec)
            .into_iter()
            .filter_map(|(place, _, p)| matches!(p, Problem::NotConnected { .. }).then(|| place.to_string()))
            .collect();
        assert_eq!(unreached, ["link `b`", "link `c`"]);
    }

    #[test]
    fn a_start_motion_names_a_revolute_joint_and_stays_in_its_range() {
        let mut spec = chain();
        spec.joints[0].range = Some([-0.5, 0.5]);
        spec.start.joints = vec![("j1".to_owned(), 0.4, 1.0), ("j9".to_owned(), 0.0, 0.0)];
        assert_eq!(
            errors(&spec),
            [(SpecPlace::Robot, "start.joints".to_owned(), Problem::NoSuchJoint { name: "j9".to_owned() })]
        );
        spec.start.joints = vec![("j1".to_owned(), 0.6, 0.0)];
        let out = Problem::OutOfRange { value: 0.6, min: -0.5, max: 0.5, unit: "rad" };
        assert_eq!(errors(&spec), [(joint(0, "j1"), "start".to_owned(), out)]);
        spec.start.joints.clear();
        spec.start.planar = DVec3::new(0.1, 0.0, 0.0);
        assert_eq!(
            errors(&spec),
            [(SpecPlace::Robot, "start.planar".to_owned(), Problem::PlanarStartNeedsPlanarMount)]
        );
        spec.start.planar = DVec3::ZERO;
        spec.start.joints = vec![("j1".to_owned(), 0.1, 0.0)];
        spec.mount = Mount::Towed { speed: 0.1, wave: None };
        let on_rig = (SpecPlace::Robot, "start".to_owned(), Problem::StartOnRig { mount: "towing rig" });
        assert!(errors(&spec).contains(&on_rig), "{:?}", errors(&spec));
    }

    #[test]
    fn a_range_needs_a_revolute_joint_and_room_for_the_rest_angle() {
        let mut spec = chain();
        spec.joints[0].range = Some([-0.5, 0.5]);
        assert!(errors(&spec).is_empty(), "{:?}", errors(&spec));
        spec.joints[0].range = Some([0.1, 0.5]);
        let bad = Problem::JointRange { lower: 0.1, upper: 0.5, half_turn: std::f64::consts::PI, unit: "rad" };
        assert_eq!(errors(&spec), [(joint(0, "j1"), "range".to_owned(), bad)]);
        spec.joints[0].range = Some([-0.5, 0.5]);
        spec.joints[0].kind = JointKind::Spherical;
        assert_eq!(
            errors(&spec),
            [(joint(0, "j1"), "range".to_owned(), Problem::RangeNeedsRevolute { kind: "spherical" })]
        );
    }

    #[test]
    fn a_servo_needs_a_joint_that_can_take_one() {
        let mut spec = chain();
        spec.joints[0].kind = JointKind::Spherical;
        spec.joints[0].servo = Some(PdGains::pd(1.0, 0.1, 1.0));
        assert_eq!(
            errors(&spec),
            [(joint(0, "j1"), "servo".to_owned(), Problem::ServoNeedsRevolute { kind: "spherical" })]
        );
    }

    #[test]
    fn names_stay_unique_once_two_axis_joints_are_expanded() {
        let mut spec = chain();
        spec.joints[0].kind = JointKind::TwoAxis { first: DVec3::Z, second: DVec3::Y };
        assert_eq!(errors(&spec), []);
        // The expansion makes `j1.1`, `j1.2` and the link `j1.stage`.
        spec.links[2].name = "j1.stage".to_owned();
        spec.joints[1].name = "j1.2".to_owned();
        let found = errors(&spec);
        assert_eq!(found.len(), 2, "{found:?}");
        assert!(matches!(&found[0].2, Problem::DuplicateName { name, .. } if name == "j1.stage"), "{found:?}");
        assert_eq!(found[0].0, joint(0, "j1"), "the two-axis joint whose link takes the name");
        assert!(matches!(&found[1].2, Problem::DuplicateName { name, .. } if name == "j1.2"), "{found:?}");
        assert_eq!(found[1].0, joint(1, "j1.2"));
        // Parallel axes are two turns about one axis.
        spec = chain();
        spec.joints[0].kind = JointKind::TwoAxis { first: DVec3::Z, second: DVec3::NEG_Z };
        assert_eq!(errors(&spec), [(joint(0, "j1"), "kind".to_owned(), Problem::ParallelAxes)]);
    }

    #[test]
    fn a_mounted_robot_keeps_the_name_mount_for_its_hinge() {
        let mut spec = chain();
        spec.joints[0].name = "mount".to_owned();
        assert_eq!(errors(&spec), []);
        spec.mount = Mount::Planar;
        assert!(matches!(&errors(&spec)[0].2, Problem::DuplicateName { name, .. } if name == "mount"));
    }

    #[test]
    fn every_built_value_is_physical_and_fits_rapiers_f32() {
        let mut spec = chain();
        spec.links[1].mass = 1e-40;
        spec.links[2].inertia = DVec3::new(1.0, f64::NAN, 1.0);
        spec.links[0].added_mass.translational = DVec3::new(0.0, -1.0, 0.0);
        spec.joints[0].parent_anchor = DVec3::new(1e5, 0.0, 0.0);
        spec.loads.push(LoadSpec { link: 5, force: DVec3::ZERO, torque: DVec3::ZERO, start: 2.0, end: 1.0 });
        let fields: Vec<String> =
            errors(&spec).into_iter().map(|(place, field, _)| format!("{place} {field}")).collect();
        assert_eq!(
            fields,
            [
                "link `a` added_mass",
                "link `b` mass",
                "link `c` inertia",
                "joint `j1` parent_anchor",
                "loads[0] link",
                "loads[0] end"
            ]
        );
    }
}
