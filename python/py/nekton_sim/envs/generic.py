"""``make_env``: a Gymnasium environment around any scene, without writing an env class.

The action drives one robot's driven joints (those with a servo): ``"torques"`` (N m, held as
each servo's feed-forward torque: on a servo of no gains, the joint's torque), ``"targets"``
(rad, the servos' target angles), each in Box(-``action_scale``, ``action_scale``); an action
outside the box is clipped to it (a learner's Gaussian policy samples past its bounds, and a
servo clamps its torque anyway). The observation is the concatenation of ``observation``'s
entries: ``"root_position"`` (3), ``"root_orientation"`` (4, w first), ``"root_velocity"`` (3),
``"root_angular_velocity"`` (3), ``"joint_angles"``, ``"joint_rates"`` (one per joint of the
robot). The reward is a function of the engine after the step and the action, or
``"forward_speed"``: the root's velocity along the scene's x axis less nothing.
"""

import gymnasium
import numpy as np
from gymnasium import spaces

from nekton_sim._native import Engine
from nekton_sim.envs.actions import checked_action

OBSERVATIONS = {
    "root_position": lambda e, r: e.link_states(r)[0, 0:3],
    "root_orientation": lambda e, r: e.link_states(r)[0, 3:7],
    "root_velocity": lambda e, r: e.link_states(r)[0, 7:10],
    "root_angular_velocity": lambda e, r: e.link_states(r)[0, 10:13],
    "joint_angles": lambda e, r: e.joint_states(r)[:, 0],
    "joint_rates": lambda e, r: e.joint_states(r)[:, 1],
}
ACTIONS = ("torques", "targets")


class SceneEnv(gymnasium.Env):
    """A scene as a Gymnasium environment (see the module's documentation)."""

    metadata = {"render_modes": []}

    def __init__(self, scene, robot, action="torques", observation=("joint_angles", "joint_rates", "root_velocity"),
                 reward="forward_speed", action_scale=1.0, control_dt=None, set=None, reset_noise_scale=0.0,
                 scene_name=None):
        if action not in ACTIONS:
            raise ValueError(f"action={action!r}: expected one of {ACTIONS}")
        unknown = [o for o in observation if o not in OBSERVATIONS]
        if unknown:
            raise ValueError(f"observation: no entry {unknown[0]!r}; the entries are {', '.join(OBSERVATIONS)}")
        if not (np.isfinite(action_scale) and action_scale > 0):
            raise ValueError(f"action_scale: expected a positive finite number, got {action_scale}")
        if reward != "forward_speed" and not callable(reward):
            raise ValueError(f"reward={reward!r}: expected 'forward_speed' or a function reward(env, action)")
        self._engine = Engine(scene, set=set, name=scene_name)
        if robot not in self._engine.robots:
            raise KeyError(f"robot `{robot}` is not in the scene (there are: {', '.join(self._engine.robots)})")
        self.robot, self._action, self._observation_names = robot, action, tuple(observation)
        self.previous_root = None
        self._reward = reward
        self._noise = reset_noise_scale
        self.dt = self._engine.dt if control_dt is None else control_dt
        self._substeps = round(self.dt / self._engine.dt)
        if self._substeps < 1 or abs(self._substeps * self._engine.dt - self.dt) > 1e-9 * self.dt:
            raise ValueError(f"control_dt: expected a whole number of the scene's steps of {self._engine.dt} s, got {self.dt}")
        driven = len(self._engine.driven_joints(robot))
        self._scale = float(action_scale)
        self.action_space = spaces.Box(-self._scale, self._scale, (driven,), dtype=np.float32)
        size = len(self._observe())
        self.observation_space = spaces.Box(-np.inf, np.inf, (size,), dtype=np.float64)

    @property
    def engine(self):
        """The engine beneath."""
        return self._engine

    def _observe(self):
        parts = [np.asarray(OBSERVATIONS[n](self._engine, self.robot), dtype=np.float64) for n in self._observation_names]
        return np.concatenate(parts)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        noise = self._noise
        self._engine.reset(seed=int(self.np_random.integers(2**63)), position=noise, angle=noise, velocity=noise)
        return self._observe(), {}

    def step(self, action):
        action = checked_action(action, self.action_space.shape, self._scale)
        self.previous_root = self._engine.link_states(self.robot)[0]
        if self._action == "torques":
            self._engine.set_joint_torques(self.robot, action)
        else:
            self._engine.set_joint_targets(self.robot, action)
        self._engine.step(self._substeps)
        if self._reward == "forward_speed":
            reward = float(self._engine.link_states(self.robot)[0, 7])
        else:
            reward = float(self._reward(self, action))
        return self._observe(), reward, False, False, {}


def make_env(scene, robot, **kwargs):
    """A :class:`SceneEnv` for ``robot`` of ``scene`` (a path or a scene's text)."""
    return SceneEnv(scene, robot, **kwargs)
