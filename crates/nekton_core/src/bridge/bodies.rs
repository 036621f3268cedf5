//! Creating rapier bodies and multibody joints for links.

use super::added_mass::{ImplicitAddedMass, JointSpaceAddedMass};
use crate::components::JointKind;
use crate::error::SpawnError;
use bevy_ecs::prelude::{Component, Entity, Resource};
use glam::{DQuat, DVec3, Vec3};
use nekton_hydro::AddedMassMatrices;
use rapier3d::prelude::{
    FixedJointBuilder, GenericJoint, GenericJointBuilder, IntegrationParameters, JointAxesMask, JointAxis,
    MassProperties, PhysicsWorld, Pose, RevoluteJointBuilder, RigidBodyBuilder, RigidBodyHandle, SphericalJointBuilder,
};

/// A link's body: the partition (rapier world) it is in and its rapier handle there. On each link
/// entity.
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinkBody {
    /// Index of its partition in [`PhysicsBridge`].
    pub partition: usize,
    /// Its handle in that partition's world.
    pub handle: RigidBodyHandle,
    /// Its place among the partition's link bodies (its state after each step).
    pub slot: usize,
}

/// One rapier world of the pool and the added mass applied around its step (the seam,
/// `added_mass/seam.rs`). Robots in different partitions cannot touch: the pool is split only with
/// contacts off.
pub(crate) struct Partition {
    pub(crate) world: PhysicsWorld,
    pub(crate) added_mass: Box<dyn JointSpaceAddedMass>,
    /// Its link bodies, by slot.
    links: Vec<RigidBodyHandle>,
    /// Each link body's state after the last step, by slot, read on the partition's own thread.
    pub(crate) states: Vec<BodyState>,
}

/// A link body's state as rapier holds it after a step: pose, velocity and angular velocity
/// (`J qd` for a multibody link, [`link_velocity`]), and whether rapier still steps it.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BodyState {
    pub(crate) position: Vec3,
    pub(crate) rotation: glam::Quat,
    pub(crate) linear_velocity: Vec3,
    pub(crate) angular_velocity: Vec3,
    pub(crate) enabled: bool,
}

impl Partition {
    fn new(world: PhysicsWorld) -> Self {
        Self { world, added_mass: Box::new(ImplicitAddedMass::default()), links: Vec::new(), states: Vec::new() }
    }

    /// Every link body's state, into `states` (whose capacity is kept).
    pub(crate) fn read_states(&mut self) {
        let Self { world, links, states, .. } = self;
        states.clear();
        states.extend(links.iter().map(|&handle| body_state(world, handle).unwrap_or_default()));
    }
}

/// A body's state as rapier holds it ([`BodyState`]), `None` if the world has no such body.
fn body_state(world: &PhysicsWorld, handle: RigidBodyHandle) -> Option<BodyState> {
    let rb = world.bodies.get(handle)?;
    let (linear_velocity, angular_velocity) = link_velocity(world, handle, rb);
    let (position, rotation, enabled) = (rb.translation(), *rb.rotation(), rb.is_enabled());
    Some(BodyState { position, rotation, linear_velocity, angular_velocity, enabled })
}

/// The rapier worlds, owned by the bridge: one, or with contacts off up to one per thread, each
/// robot whole in one of them (round robin in spawn order), stepped in parallel. A robot's step
/// is the same in any partition: rapier's step of a body that touches nothing reads nothing of
/// the other bodies in its world (`tests/engine/partitions.rs` holds every robot to the same bits
/// for 1, 2 and 3 partitions).
#[derive(Resource)]
pub struct PhysicsBridge {
    pub(crate) partitions: Vec<Partition>,
    /// The partition the robot being spawned goes into.
    current: usize,
    /// Robots begun so far (the round robin's count).
    robots: usize,
    /// How many partitions robots are spread over (1 with contacts on).
    spread: usize,
    /// The threads that step the partitions, one per partition, started at the first step with
    /// several (none if they could not be: the partitions then step one after another, to the
    /// same numbers).
    threads: std::sync::OnceLock<Option<rayon::ThreadPool>>,
    /// Speed beyond which a link counts as diverged, m/s.
    pub(crate) max_speed: f32,
    /// Angular speed beyond which a link counts as diverged, rad/s.
    pub(crate) max_angular_speed: f32,
}

/// What rapier needs to know of a link's body.
#[derive(Clone, Copy, Debug)]
pub struct BodySpec {
    /// World position of the centre of mass.
    pub position: DVec3,
    /// World orientation.
    pub rotation: DQuat,
    /// Mass in rapier: true mass plus the isotropic added mass, kg.
    pub mass: f64,
    /// Principal inertia in rapier: own inertia plus the diagonal added inertia, kg m^2.
    pub inertia: DVec3,
    /// A fixed body (a robot mounted rigidly to the world).
    pub fixed: bool,
    /// Contact geometry, if contacts are on.
    pub collider: Option<nekton_hydro::Shape>,
    /// Moved by a prescribed motion (a kinematic body).
    pub kinematic: bool,
}

impl PhysicsBridge {
    /// An empty world stepping at `dt` with `solver_iterations` substeps (1 avoids rapier's
    /// one-substep lag of user forces on multibodies), in one partition.
    #[must_use]
    pub fn new(dt: f64, solver_iterations: usize, max_speed: f64, max_angular_speed: f64) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vec3::ZERO;
        world.integration_parameters = IntegrationParameters {
            dt: dt as f32,
            num_solver_iterations: solver_iterations.max(1),
            ..IntegrationParameters::default()
        };
        Self {
            partitions: vec![Partition::new(world)],
            current: 0,
            robots: 0,
            spread: 1,
            threads: std::sync::OnceLock::new(),
            max_speed: max_speed as f32,
            max_angular_speed: max_angular_speed as f32,
        }
    }

    /// Spreads the robots spawned from now on over up to `partitions` worlds, stepped on as many
    /// threads (at least 1; call before the first robot). Only for robots that cannot touch
    /// (contacts off).
    pub(crate) fn spread_over(&mut self, partitions: usize) {
        self.spread = partitions.max(1);
    }

    /// Begins a robot: the partition its bodies go into, the next in turn (a new world, with the
    /// first's settings, when it is first used).
    pub(crate) fn begin_robot(&mut self) {
        self.current = self.robots % self.spread;
        self.robots += 1;
        while self.partitions.len() <= self.current {
            let mut world = PhysicsWorld::new();
            world.gravity = Vec3::ZERO;
            world.integration_parameters = self.partitions[0].world.integration_parameters;
            self.partitions.push(Partition::new(world));
        }
    }

    /// The world robots are being spawned into.
    fn world_mut(&mut self) -> &mut PhysicsWorld {
        &mut self.partitions[self.current].world
    }

    /// Runs `step` on every partition: in parallel on the bridge's threads when there are
    /// several (the calling thread waits).
    pub(crate) fn each_partition(&mut self, step: impl Fn(&mut Partition) + Sync) {
        let count = self.partitions.len();
        let threads = if count > 1 {
            self.threads.get_or_init(|| rayon::ThreadPoolBuilder::new().num_threads(count).build().ok()).as_ref()
        } else {
            None
        };
        match threads {
            Some(threads) => {
                let partitions = &mut self.partitions[..];
                threads.install(|| step_halves(partitions, &step));
            }
            _ => self.partitions.iter_mut().for_each(step),
        }
    }

    /// Inserts a link's body into the current robot's partition: dynamic (or fixed), centre of
    /// mass at the body origin, with a massless collider when contacts are on.
    pub fn insert_body(&mut self, spec: &BodySpec) -> LinkBody {
        let pose = Pose::from_parts(spec.position.as_vec3(), spec.rotation.as_quat().normalize());
        let builder = if spec.kinematic {
            RigidBodyBuilder::kinematic_position_based()
        } else if spec.fixed {
            RigidBodyBuilder::fixed()
        } else {
            RigidBodyBuilder::dynamic()
        };
        let props = MassProperties::new(Vec3::ZERO, spec.mass as f32, spec.inertia.as_vec3());
        let body = builder.pose(pose).additional_mass_properties(props).gravity_scale(0.0).can_sleep(false).build();
        let partition = self.current;
        let world = self.world_mut();
        let handle = world.insert_body(body);
        if let Some(shape) = &spec.collider {
            super::colliders::attach(world, handle, shape);
        }
        let PhysicsWorld { bodies, colliders, .. } = world;
        bodies[handle].recompute_mass_properties_from_colliders(colliders);
        let links = &mut self.partitions[partition].links;
        links.push(handle);
        LinkBody { partition, handle, slot: links.len() - 1 }
    }

    /// Completes a robot: clears the default angular damping rapier gives every multibody joint
    /// (0.1 N m s/rad, far more than a small swimmer's joints have), and registers the links
    /// whose added mass has a part rapier's mass properties cannot carry (its anisotropic rest and
    /// coupling, `AddedMassMatrices::rest`) for the implicit treatment. Returns the link of a
    /// registered free body (a single rigid body, no multibody): the bridge steps its whole
    /// Kirchhoff force, Munk moment and gyroscopic torque included, so rapier's gyroscopic forces
    /// are off on it and the Hydro set must not add the Munk moment.
    pub fn finish_robot(
        &mut self,
        root: RigidBodyHandle,
        links: Vec<(RigidBodyHandle, Entity, AddedMassMatrices, AddedMassMatrices)>,
    ) -> Option<Entity> {
        let Partition { world, added_mass, .. } = &mut self.partitions[self.current];
        let PhysicsWorld { bodies, multibody_joints, .. } = world;
        let multibody = multibody_joints.rigid_body_link(root).copied();
        if let Some(link) = multibody
            && let Some(multibody) = multibody_joints.get_multibody_mut(link.multibody)
        {
            // Settle the root's type now (a fixed anchor root has no free joint), so that the
            // degrees of freedom do not change at the first step.
            multibody.forward_kinematics(bodies, true);
            multibody.damping_mut().fill(0.0);
            multibody.set_self_contacts_enabled(false);
        }
        let registered = added_mass.register(root, links);
        match (multibody, registered.as_slice()) {
            (None, &[(handle, entity)]) if bodies.get(handle).is_some_and(|rb| rb.is_dynamic()) => {
                bodies.get_mut(handle)?.enable_gyroscopic_forces(false);
                Some(entity)
            }
            _ => None,
        }
    }

    /// Marks a link body's colliders with its entity, so that contacts name their robot.
    pub fn tag_colliders(&mut self, handle: RigidBodyHandle, entity: Entity) {
        let PhysicsWorld { bodies, colliders, .. } = self.world_mut();
        if let Some(rb) = bodies.get(handle) {
            for &c in rb.colliders() {
                if let Some(collider) = colliders.get_mut(c) {
                    collider.user_data = entity.to_bits() as u128;
                }
            }
        }
    }

    /// Builds the pool's floor and walls (in the first partition: with contacts on there is one).
    pub fn insert_pool(&mut self, pool: &super::PoolSpec) {
        super::colliders::insert_pool(&mut self.partitions[0].world, pool);
    }

    /// Inserts a fixed anchor body in the world (the world side of a mounted robot's joint).
    pub fn insert_anchor(&mut self, position: DVec3, rotation: DQuat) -> RigidBodyHandle {
        let pose = Pose::from_parts(position.as_vec3(), rotation.as_quat().normalize());
        self.world_mut().insert_body(RigidBodyBuilder::fixed().pose(pose).build())
    }

    /// Joins `child` to `parent` by a multibody joint with the given anchors (parent's, child's,
    /// each in its body's frame) and, on a revolute joint, the range its angle is held in (rad;
    /// rapier's joint limit).
    pub fn insert_joint(
        &mut self,
        parent: RigidBodyHandle,
        child: RigidBodyHandle,
        kind: JointKind,
        [parent_anchor, child_anchor]: [DVec3; 2],
        range: Option<[f64; 2]>,
        name: &str,
    ) -> Result<(), SpawnError> {
        let (a1, a2) = (parent_anchor.as_vec3(), child_anchor.as_vec3());
        let mut joint: GenericJoint = match kind {
            JointKind::Revolute { axis } => RevoluteJointBuilder::new(axis.as_vec3().normalize())
                .local_anchor1(a1)
                .local_anchor2(a2)
                .contacts_enabled(false)
                .into(),
            JointKind::Spherical => {
                SphericalJointBuilder::new().local_anchor1(a1).local_anchor2(a2).contacts_enabled(false).into()
            }
            JointKind::Fixed => {
                FixedJointBuilder::new().local_anchor1(a1).local_anchor2(a2).contacts_enabled(false).into()
            }
            JointKind::Planar => {
                GenericJointBuilder::new(JointAxesMask::LIN_Z | JointAxesMask::ANG_X | JointAxesMask::ANG_Y)
                    .local_anchor1(a1)
                    .local_anchor2(a2)
                    .contacts_enabled(false)
                    .build()
            }
            // Expanded into two revolutes by the spawner before it reaches rapier.
            JointKind::TwoAxis { .. } => return Err(SpawnError::JointRejected { joint: name.to_owned() }),
        };
        if let (JointKind::Revolute { .. }, Some([lower, upper])) = (kind, range) {
            joint.set_limits(JointAxis::AngX, [lower as f32, upper as f32]);
        }
        self.world_mut()
            .insert_multibody_joint(parent, child, joint)
            .map(|_| ())
            .ok_or_else(|| SpawnError::JointRejected { joint: name.to_owned() })
    }

    /// Sets the armature of the degrees of freedom of the joint whose child is `child`, in rapier's
    /// order (linear before angular): added to their diagonal of the joint-space mass matrix.
    pub fn set_armature(&mut self, child: RigidBodyHandle, armature: &[f64]) {
        let multibody_joints = &mut self.world_mut().multibody_joints;
        let Some(link) = multibody_joints.rigid_body_link(child).copied() else { return };
        let Some(multibody) = multibody_joints.get_multibody_mut(link.multibody) else { return };
        let Some(dof) = multibody.link(link.id).map(|l| l.assembly_id()) else { return };
        for (i, &value) in armature.iter().enumerate() {
            multibody.armature_mut()[dof + i] = value as f32;
        }
    }

    /// Sets joints of a multibody in motion (or a one-link robot's body): each entry is a joint's
    /// child body, its free
    /// coordinates (from the rest layout, where all are zero) and their rates, in rapier's order
    /// (linear before angular); the link bodies are moved to match (read them back with
    /// [`link_state`](Self::link_state)).
    pub fn set_joint_motion(&mut self, joints: &[(RigidBodyHandle, Vec<f64>, Vec<f64>)]) {
        let PhysicsWorld { bodies, multibody_joints, .. } = self.world_mut();
        let mut moved = Vec::new();
        for (handle, coordinates, rates) in joints {
            let Some(link) = multibody_joints.rigid_body_link(*handle).copied() else {
                // A one-link robot is a single rigid body, not a multibody: its free joint's
                // rates are its own velocity.
                if let (Some(body), [vx, vy, vz, wx, wy, wz]) = (bodies.get_mut(*handle), rates.as_slice()) {
                    body.set_linvel(Vec3::new(*vx as f32, *vy as f32, *vz as f32), true);
                    body.set_angvel(Vec3::new(*wx as f32, *wy as f32, *wz as f32), true);
                }
                continue;
            };
            let Some(multibody) = multibody_joints.get_multibody_mut(link.multibody) else { continue };
            let Some(dof) = multibody.link(link.id).map(|l| l.assembly_id()) else { continue };
            let displacement: Vec<f32> = coordinates.iter().map(|&q| q as f32).collect();
            if let Some(mb_link) = multibody.link_mut(link.id) {
                mb_link.joint.apply_displacement(&displacement);
            }
            let mut velocity = multibody.generalized_velocity_mut();
            for (i, &rate) in rates.iter().enumerate() {
                velocity[dof + i] = rate as f32;
            }
            if !moved.contains(&link.multibody) {
                moved.push(link.multibody);
            }
        }
        for handle in moved {
            if let Some(multibody) = multibody_joints.get_multibody_mut(handle) {
                multibody.forward_kinematics(bodies, false);
                multibody.update_rigid_bodies(bodies, true);
            }
        }
    }

    /// A body's pose and velocity as rapier holds them: position, orientation, velocity and
    /// angular velocity (for a multibody link, its body Jacobian times the generalized velocity).
    #[must_use]
    pub fn link_state(&self, body: LinkBody) -> Option<(Vec3, glam::Quat, Vec3, Vec3)> {
        let s = body_state(&self.partitions.get(body.partition)?.world, body.handle)?;
        Some((s.position, s.rotation, s.linear_velocity, s.angular_velocity))
    }

    /// How deep a link of `shape` at `position`, `rotation` would start inside a link already in
    /// the world, and that link's entity (colliders exist only with contacts on); `None` if it
    /// overlaps none by more than `slack` m.
    #[must_use]
    pub fn overlap(
        &self,
        shape: &nekton_hydro::Shape,
        position: DVec3,
        rotation: DQuat,
        slack: f64,
    ) -> Option<(Entity, f64)> {
        let pose = Pose::from_parts(position.as_vec3(), rotation.as_quat().normalize());
        let (data, depth) = self
            .partitions
            .iter()
            .filter_map(|p| super::colliders::deepest_overlap(&p.world, shape, pose, slack))
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        Some((Entity::try_from_bits(data as u64)?, depth))
    }

    /// Mass and principal inertia rapier holds for a body (what the engine built).
    #[must_use]
    pub fn mass_properties(&self, body: LinkBody) -> Option<(f64, DVec3)> {
        let body = self.partitions.get(body.partition)?.world.bodies.get(body.handle)?;
        let props = body.mass_properties().local_mprops;
        Some((props.mass() as f64, props.principal_inertia().as_dvec3()))
    }
}

/// `step` on every partition, the two halves of the slice in parallel (`rayon::join`: its jobs
/// live on the stack, so a step allocates nothing for them).
fn step_halves(partitions: &mut [Partition], step: &(impl Fn(&mut Partition) + Sync)) {
    match partitions {
        [] => {}
        [one] => step(one),
        _ => {
            let (left, right) = partitions.split_at_mut(partitions.len() / 2);
            rayon::join(|| step_halves(left, step), || step_halves(right, step));
        }
    }
}

/// A body's velocity and angular velocity: for a multibody link `J qd`, its body Jacobian (at the
/// current pose) times the multibody's generalized velocity, since rapier leaves the link bodies'
/// own velocities at their start-of-step values after its last substep; otherwise the body's.
pub(crate) fn link_velocity(
    world: &PhysicsWorld,
    handle: RigidBodyHandle,
    rb: &rapier3d::prelude::RigidBody,
) -> (Vec3, Vec3) {
    match world.multibody_joints.rigid_body_link(handle) {
        Some(link) => {
            let multibody = world.multibody_joints.get_multibody(link.multibody).expect("the link's multibody");
            let (j, qd) = (multibody.body_jacobian(link.id), multibody.generalized_velocity());
            // The Jacobian's column-major slice (six entries a column) against the velocities, in
            // the order of `J qd`'s sums, without a bounds check per entry.
            let (columns, qd) = (j.as_slice().chunks_exact(6), qd.as_slice());
            let row = |r: usize| columns.clone().zip(qd).map(|(col, v)| col[r] * v).sum::<f32>();
            (Vec3::new(row(0), row(1), row(2)), Vec3::new(row(3), row(4), row(5)))
        }
        None => (rb.linvel(), rb.angvel()),
    }
}
