"""``nekton/Swimmer-v0``: Gymnasium's Swimmer-v5 on Nekton's physics.

Gymnasium's body (``scenes/swimmer.ron`` says how its XML maps), its actions (two motors, Box(-1,
1, (2,)), times the gear of 150 N m), its observation (the root's angle and the two joint angles,
then the root's velocity, its turn rate and the joint rates; with
``exclude_current_positions_from_observation=False`` the root's x, y first), its reward
(``forward_reward_weight`` times the root's forward velocity, less ``ctrl_cost_weight`` times
the squared action), its ``info`` keys and keyword arguments, frame skip 4 of 0.01 s: code written
for ``Swimmer-v5`` runs on it unchanged.

The root's position is Swimmer's: the torso's frame, 1 m behind the torso capsule's centre along
its axis (MuJoCo puts the torso body's origin there, its capsule from 0.5 to 1.5 m ahead).

Two waters: ``fluid="nekton"`` (the default), Nekton's drag and implicit added mass
(``scenes/swimmer.ron``, whose comment gives the coefficients), water that behaves like water;
``fluid="mujoco"``, MuJoCo's own inertia-box model of the XML and nothing else
(``scenes/swimmer_mujoco.ron``), the physics Swimmer-v5 runs on, with Nekton's step.

The reset noise (``reset_noise_scale``, uniform, as Swimmer-v5's) moves every one of Swimmer's
qpos and qvel: the root's x, y and yaw, both joint angles, the root's two rates along x and y,
its turn rate and both joint rates; Nekton draws them from its own generator (ChaCha8, seeded
from the env's), so a seed does not give MuJoCo's numbers, and it moves the torso capsule's
centre where MuJoCo moves the torso frame 1 m behind it (so the frame's x, y also move with the
noise of the turn); the rates are the frame's, the planar mount's point. The joints keep the XML's range of
+-100 degrees and every armature (the root's as the planar mount's ``mount_armature``).
"""

from importlib import resources

import gymnasium
import numpy as np
from gymnasium import spaces

from nekton_sim._native import Engine
from nekton_sim.envs.actions import checked_action as checked
from nekton_sim.envs.swimmer_state import qpos_qvel

#: The motors' gear, N m per unit of action.
GEAR = 150.0
#: The robot's name in the scene.
ROBOT = "swimmer"
#: The scene of each water, in the package.
SCENES = {"nekton": "scenes/swimmer.ron", "mujoco": "scenes/swimmer_mujoco.ron"}


def check_arguments(fluid, forward_reward_weight, ctrl_cost_weight, reset_noise_scale, frame_skip):
    """Swimmer-v5's keyword arguments, each in range."""
    if fluid not in SCENES:
        raise ValueError(f"fluid={fluid!r}: expected one of {tuple(SCENES)}")
    for name, value in [("forward_reward_weight", forward_reward_weight), ("ctrl_cost_weight", ctrl_cost_weight),
                        ("reset_noise_scale", reset_noise_scale)]:
        if not np.isfinite(value) or value < 0:
            raise ValueError(f"{name}: expected a finite number >= 0, got {value}")
    if reset_noise_scale > np.pi / 2:
        # A joint bent or a root turned by more than a quarter turn: the engine's bound.
        raise ValueError(f"reset_noise_scale: expected at most pi/2 (a quarter turn), got {reset_noise_scale}")
    if int(frame_skip) != frame_skip or frame_skip < 1:
        raise ValueError(f"frame_skip: expected a whole number >= 1, got {frame_skip}")


def checked_action(action):
    """An action as two finite numbers, clipped to [-1, 1]."""
    return checked(action, (2,), 1.0)


def reset_noise(scale):
    """Swimmer-v5's reset noise as the engine's perturbation: every qpos and qvel component."""
    return {key: scale for key in ("position", "angle", "velocity", "joint_angle", "joint_rate", "turn_rate")}


def info(qpos, velocity, forward, ctrl):
    """Swimmer-v5's ``info``."""
    return {
        "x_position": qpos[0],
        "y_position": qpos[1],
        "distance_from_origin": float(np.linalg.norm(qpos[:2])),
        "x_velocity": velocity[0],
        "y_velocity": velocity[1],
        "reward_forward": forward,
        "reward_ctrl": ctrl,
    }


class SwimmerEnv(gymnasium.Env):
    """Gymnasium's Swimmer-v5 task in Nekton's water (see the module's documentation)."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        fluid="nekton",
        forward_reward_weight=1.0,
        ctrl_cost_weight=1e-4,
        reset_noise_scale=0.1,
        exclude_current_positions_from_observation=True,
        frame_skip=4,
    ):
        check_arguments(fluid, forward_reward_weight, ctrl_cost_weight, reset_noise_scale, frame_skip)
        scene = resources.files("nekton_sim").joinpath(SCENES[fluid])
        self._engine = Engine(str(scene))
        self._forward_reward_weight = forward_reward_weight
        self._ctrl_cost_weight = ctrl_cost_weight
        self._reset_noise_scale = reset_noise_scale
        self._exclude_positions = exclude_current_positions_from_observation
        self.frame_skip = int(frame_skip)
        self.dt = 0.01 * self.frame_skip
        self._substeps = round(self.dt / self._engine.dt)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        size = 8 if self._exclude_positions else 10
        self.observation_space = spaces.Box(-np.inf, np.inf, (size,), dtype=np.float64)

    def _state(self):
        """Swimmer's qpos (x, y, root angle, two joint angles) and qvel, from the engine."""
        return qpos_qvel(self._engine.link_states(ROBOT)[0], self._engine.joint_states(ROBOT))

    def _observation(self, qpos, qvel):
        position = qpos[2:] if self._exclude_positions else qpos
        return np.concatenate([position, qvel]).astype(np.float64)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self._engine.reset(seed=int(self.np_random.integers(2**63)), **reset_noise(self._reset_noise_scale))
        qpos, qvel = self._state()
        return self._observation(qpos, qvel), info(qpos, np.zeros(2), 0.0, 0.0)

    def step(self, action):
        action = checked_action(action)
        before, _ = self._state()
        self._engine.set_joint_torques(ROBOT, GEAR * action)
        self._engine.step(self._substeps)
        qpos, qvel = self._state()
        velocity = (qpos[:2] - before[:2]) / self.dt
        forward = self._forward_reward_weight * velocity[0]
        ctrl = -self._ctrl_cost_weight * float(np.sum(np.square(action)))
        return self._observation(qpos, qvel), forward + ctrl, False, False, info(qpos, velocity, forward, ctrl)
