"""``SwimmerVectorEnv``: N Swimmers stepped in one call, in parallel on every core with the
interpreter released (``nekton_sim._native.Batch``), each copy bit for bit the
:class:`~nekton_sim.envs.SwimmerEnv` seeded as Gymnasium's ``SyncVectorEnv`` seeds its envs
(``seed + i``), with Gymnasium 1.x's next-step autoreset: the step after a copy's episode ends
resets that copy and returns its first observation, with reward 0 and neither flag set.

An episode ends by truncation after ``max_episode_steps`` steps (1000, as the registered single
env's), or, for a copy that diverges, by termination with ``info["divergence"]`` saying where
(a single env raises ``DivergenceError`` instead; a batch goes on with the other copies).
"""

from importlib import resources

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from nekton_sim._native import Batch
from nekton_sim.envs.swimmer import GEAR, ROBOT, SCENES, check_arguments, checked_action, info, reset_noise
from nekton_sim.envs.swimmer_state import qpos_qvel


class SwimmerVectorEnv(VectorEnv):
    """``num_envs`` Swimmers in one batch (see the module's documentation)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs, fluid="nekton", forward_reward_weight=1.0, ctrl_cost_weight=1e-4,
                 reset_noise_scale=0.1, exclude_current_positions_from_observation=True, frame_skip=4,
                 max_episode_steps=1000):
        check_arguments(fluid, forward_reward_weight, ctrl_cost_weight, reset_noise_scale, frame_skip)
        if int(max_episode_steps) != max_episode_steps or max_episode_steps < 1:
            raise ValueError(f"max_episode_steps: expected a whole number >= 1, got {max_episode_steps}")
        self.num_envs = int(num_envs)
        self._batch = Batch(str(resources.files("nekton_sim").joinpath(SCENES[fluid])), self.num_envs)
        self._weights = (forward_reward_weight, ctrl_cost_weight)
        self._noise = reset_noise_scale
        self._exclude_positions = exclude_current_positions_from_observation
        self.dt = 0.01 * int(frame_skip)
        self._substeps = round(self.dt / self._batch.dt)
        self._max_steps = int(max_episode_steps)
        self.single_action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        size = 8 if self._exclude_positions else 10
        self.single_observation_space = spaces.Box(-np.inf, np.inf, (size,), dtype=np.float64)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self._rngs = [seeding.np_random()[0] for _ in range(self.num_envs)]
        self._elapsed = np.zeros(self.num_envs, dtype=np.int64)
        self._ended = np.zeros(self.num_envs, dtype=bool)

    def _states(self):
        links, joints = self._batch.link_states(ROBOT), self._batch.joint_states(ROBOT)
        return [qpos_qvel(links[i, 0], joints[i]) for i in range(self.num_envs)]

    def _observation(self, qpos, qvel):
        position = qpos[2:] if self._exclude_positions else qpos
        return np.concatenate([position, qvel]).astype(np.float64)

    def _reset_copy(self, i):
        self._batch.reset(i, seed=int(self._rngs[i].integers(2**63)), **reset_noise(self._noise))
        self._elapsed[i] = 0
        self._ended[i] = False

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, int) else list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected an int or {self.num_envs} seeds, got {len(seeds)}")
            self._rngs = [seeding.np_random(s)[0] for s in seeds]
        for i in range(self.num_envs):
            self._reset_copy(i)
        states = self._states()
        observations = np.stack([self._observation(q, v) for q, v in states])
        infos = {}
        for i, (qpos, _) in enumerate(states):
            infos = self._add_info(infos, info(qpos, np.zeros(2), 0.0, 0.0), i)
        return observations, infos

    def step(self, actions):
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != (self.num_envs, 2):
            raise ValueError(f"actions: expected shape ({self.num_envs}, 2), got {actions.shape}")
        clipped = np.stack([checked_action(a) for a in actions])
        restarting = self._ended.copy()
        for i in np.flatnonzero(restarting):
            self._reset_copy(i)
        before = self._states()
        self._batch.set_joint_torques(ROBOT, GEAR * clipped)
        diverged = self._batch.step(self._substeps, ~restarting)
        after = self._states()
        observations = np.empty((self.num_envs,) + self.single_observation_space.shape)
        rewards = np.zeros(self.num_envs)
        terminated = np.zeros(self.num_envs, dtype=bool)
        truncated = np.zeros(self.num_envs, dtype=bool)
        infos = {}
        forward_weight, ctrl_weight = self._weights
        for i in range(self.num_envs):
            qpos, qvel = after[i]
            observations[i] = self._observation(qpos, qvel)
            if restarting[i]:
                infos = self._add_info(infos, info(qpos, np.zeros(2), 0.0, 0.0), i)
                continue
            velocity = (qpos[:2] - before[i][0][:2]) / self.dt
            forward = forward_weight * velocity[0]
            ctrl = -ctrl_weight * float(np.sum(np.square(clipped[i])))
            rewards[i] = forward + ctrl
            self._elapsed[i] += 1
            step_info = info(qpos, velocity, forward, ctrl)
            if diverged[i]:
                terminated[i] = True
                step_info["divergence"] = self._batch.divergence(i)
            truncated[i] = not terminated[i] and self._elapsed[i] >= self._max_steps
            infos = self._add_info(infos, step_info, i)
        self._ended = terminated | truncated
        return observations, rewards, terminated, truncated, infos
