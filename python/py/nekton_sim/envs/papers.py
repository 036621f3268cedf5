"""The environments of the papers' robots:

- ``nekton/Fish-v0``: paper 000's three-link fish (``scenes/p000_three_link_fish.ron``, held in
  the plane as the paper's model is). Actions: its two joints' target angles, Box(-1, 1, (2,))
  times 0.6 rad (the fitted body wave's largest joint angle is about 0.5 rad). Observation: the
  joint angles and rates, the head's velocity and angular velocity. Reward: the head's forward
  speed less its servos' positive power over its weight, ``u - P+ / (m g)`` (m/s), that is
  ``u (1 - CoT)``: forward speed less cost of transport, in units of speed, and defined at a
  standstill where the cost of transport is not.
  It steps 0.02 s per action (20 engine steps of the scene's 1 ms) and takes the scene as
  shipped, with the published parameters; its gait is replaced by the held targets from the first
  step. A :class:`~nekton_sim.envs.generic.SceneEnv`.

- ``nekton/SeaLion-v0``: paper 004's SEAMOUR (``scenes/p004_sealion.ron``, its fitted
  coefficients). Actions: the six foreflipper joints' target angles (pitch, yaw, roll of the left
  flipper, then of the right), Box(-1, 1, (6,)) times 100 degrees (the characteristic stroke's
  largest angle, its yaw); the head, the pelvis and the hind flippers are held at their rest angle
  0, as that stroke holds them. Each action is reached by a first-order hold: the targets move
  in a straight line from the last action's to this one's over the 0.05 s of the step (50 engine
  steps), as a servo controller interpolates its goal positions (the servos' target rate stays
  0: a target rate of that line's slope makes the damping's feed-forward, ``K_d qd*``, saturate
  the servos under random actions, and the run diverges at once); a target stepped at once saturates
  the flipper servos (10 N m), and their explicit clamp then excites the foreflipper chain's
  fast mode (at rest its pitch and roll axes are parallel, with only the small intermediate links
  between them) and the run diverges within a second. Observation: the main body's orientation
  (w first), velocity and angular velocity, then the six joints' angles and rates (22 numbers).
  Reward: the main body's forward travel along the scene's x in the step, m; so an episode's
  return is the distance swum and a stroke cycle's share of it the distance per cycle, the
  measure the sea-lion group's own learning used. 200 steps an episode (10 s, three strokes of
  the characteristic stroke's 3 s and a bit). Its own class, since it drives some of the
  robot's joints and holds its actions over the step.
"""

import gymnasium
import numpy as np
from gymnasium import spaces

from nekton_sim._native import Engine, shipped_scene
from nekton_sim.envs.actions import checked_action
from nekton_sim.envs.generic import SceneEnv

#: Standard gravity, m/s^2 (the cost of transport's normalisation).
GRAVITY = 9.80665


def fish_reward(env, action):
    """The head's forward speed less the servos' positive power over the fish's weight."""
    root = env.engine.link_states(env.robot)[0]
    joints = env.engine.joint_states(env.robot)
    power = float(np.sum(np.maximum(joints[:, 2] * joints[:, 1], 0.0)))
    return float(root[7]) - power / (env.engine.dry_mass(env.robot) * GRAVITY)


class FishEnv(SceneEnv):
    """``nekton/Fish-v0`` (see the module's documentation)."""

    def __init__(self, reset_noise_scale=0.0):
        path = "scenes/p000_three_link_fish.ron"
        super().__init__(shipped_scene(path), "fish000", action="targets", action_scale=0.6, scene_name=path,
                         observation=("joint_angles", "joint_rates", "root_velocity", "root_angular_velocity"),
                         reward=fish_reward, control_dt=0.02, reset_noise_scale=reset_noise_scale)


#: SEAMOUR's foreflipper joints, the actions' order.
FOREFLIPPER = ("fore_left_pitch", "fore_left_yaw", "fore_left_roll", "fore_right_pitch", "fore_right_yaw",
               "fore_right_roll")


class SeaLionEnv(gymnasium.Env):
    """``nekton/SeaLion-v0`` (see the module's documentation)."""

    metadata = {"render_modes": []}
    #: The scene, shipped in the package.
    SCENE = "scenes/p004_sealion.ron"
    #: One action's span, s, and the engine steps it takes (the scene's 1 ms).
    CONTROL_DT, SUBSTEPS = 0.05, 50
    #: The actions' scale, rad (100 degrees).
    SCALE = np.deg2rad(100.0)

    def __init__(self, reset_noise_scale=0.0):
        if not (np.isfinite(reset_noise_scale) and 0.0 <= reset_noise_scale <= 0.1):
            raise ValueError(f"reset_noise_scale: expected a number from 0 to 0.1, got {reset_noise_scale}")
        self._engine = Engine(shipped_scene(self.SCENE), name=self.SCENE)
        self.robot = self._engine.robots[0]
        driven = list(self._engine.driven_joints(self.robot))
        self._flippers = np.array([driven.index(j) for j in FOREFLIPPER])
        self._joints = np.array([list(self._engine.joints(self.robot)).index(j) for j in FOREFLIPPER])
        self._targets = np.zeros(len(driven))
        self._noise = reset_noise_scale
        self.dt = self.CONTROL_DT
        self.action_space = spaces.Box(-1.0, 1.0, (len(FOREFLIPPER),), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, (22,), dtype=np.float64)

    @property
    def engine(self):
        """The engine beneath."""
        return self._engine

    def _observe(self):
        root = self._engine.link_states(self.robot)[0]
        joints = self._engine.joint_states(self.robot)[self._joints]
        return np.concatenate([root[3:13], joints[:, 0], joints[:, 1]]).astype(np.float64)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        noise = self._noise
        self._engine.reset(seed=int(self.np_random.integers(2**63)), position=noise, angle=noise, velocity=noise)
        self._targets[:] = 0.0
        return self._observe(), {}

    def step(self, action):
        action = checked_action(action, self.action_space.shape, 1.0)
        start = self._targets.copy()
        end = start.copy()
        end[self._flippers] = self.SCALE * action
        x0 = self._engine.link_states(self.robot)[0, 0]
        for k in range(1, self.SUBSTEPS + 1):
            self._engine.set_joint_targets(self.robot, start + (end - start) * (k / self.SUBSTEPS))
            self._engine.step(1)
        self._targets = end
        travel = float(self._engine.link_states(self.robot)[0, 0] - x0)
        return self._observe(), travel, False, False, {"forward_travel": travel}
