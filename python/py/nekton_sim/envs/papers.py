"""An environment of a paper's robot, on :class:`~nekton_sim.envs.generic.SceneEnv`:

- ``nekton/Fish-v0``: paper 000's three-link fish (``scenes/p000_three_link_fish.ron``, held in
  the plane as the paper's model is). Actions: its two joints' target angles, Box(-1, 1, (2,))
  times 0.6 rad (the fitted body wave's largest joint angle is about 0.5 rad). Observation: the
  joint angles and rates, the head's velocity and angular velocity. Reward: the head's forward
  speed less its servos' positive power over its weight, ``u - P+ / (m g)`` (m/s), that is
  ``u (1 - CoT)``: forward speed less cost of transport, in units of speed, and defined at a
  standstill where the cost of transport is not.
It steps 0.02 s per action (20 engine steps of the scene's 1 ms) and takes the scene as shipped,
with the published parameters; its gait is replaced by the held targets from the first step.

SEAMOUR (paper 004) is not an environment yet: under random flipper targets (check_env's random
actions, Box(-1, 1) rad or even 0.3 rad) a two-axis flipper joint's small intermediate link spins
past the engine's bound within 0.4 s and the run diverges; a rate-limited action, or a stiffer
treatment of those stage links, comes first.
"""

import numpy as np

from nekton_sim._native import shipped_scene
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
