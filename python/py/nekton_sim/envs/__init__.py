"""Gymnasium environments on Nekton's physics, registered under the ``nekton/`` namespace when
``nekton_sim`` is imported (with gymnasium installed):

- ``nekton/Swimmer-v0``: Gymnasium's Swimmer-v5 task (its body, actions, observation, reward,
  ``info`` and keyword arguments) in Nekton's water (:class:`SwimmerEnv`); ``gymnasium.make_vec(
  "nekton/Swimmer-v0", num_envs=N, vectorization_mode="vector_entry_point")`` gives
  :class:`SwimmerVectorEnv`, N copies stepped in parallel in one call;
- ``nekton/Fish-v0``: paper 000's fish, ``nekton/SeaLion-v0``: paper 004's SEAMOUR
  (:mod:`nekton_sim.envs.papers` says their actions and rewards).

``make_env`` wraps a lab's own scene without writing an env class.
"""

from nekton_sim.envs.generic import SceneEnv, make_env
from nekton_sim.envs.papers import FishEnv, SeaLionEnv
from nekton_sim.envs.swimmer import SwimmerEnv
from nekton_sim.envs.swimmer_vector import SwimmerVectorEnv

__all__ = ["FishEnv", "SceneEnv", "SeaLionEnv", "SwimmerEnv", "SwimmerVectorEnv", "make_env", "register_envs"]


def register_envs():
    """Registers the ``nekton/`` environments with gymnasium (done on import)."""
    import gymnasium

    if "nekton/Swimmer-v0" not in gymnasium.registry:
        gymnasium.register(
            "nekton/Swimmer-v0",
            entry_point="nekton_sim.envs.swimmer:SwimmerEnv",
            vector_entry_point="nekton_sim.envs.swimmer_vector:SwimmerVectorEnv",
            max_episode_steps=1000,
        )
        gymnasium.register("nekton/Fish-v0", entry_point="nekton_sim.envs.papers:FishEnv", max_episode_steps=1000)
        gymnasium.register("nekton/SeaLion-v0", entry_point="nekton_sim.envs.papers:SeaLionEnv", max_episode_steps=200)
