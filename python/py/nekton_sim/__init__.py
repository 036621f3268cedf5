"""Nekton from Python: load a scene (with ``--set`` overrides), step it, read its robots' states as
numpy arrays, steer its joints and loads between steps, reset it (seeded).

Import it as ``import nekton_sim as nekton``: the distribution is ``nekton-sim`` because ``nekton``
on the package index is an unrelated project, and the import name differs too, so that both can
be installed side by side.

>>> import nekton_sim as nekton
>>> engine = nekton.Engine("scenes/p000_three_link_fish.ron", set={"robots[fish000].gait.frequency": 1.5})
>>> engine.step(1000)
>>> engine.root_states().shape
(1, 13)
"""

from nekton_sim._native import ENGINE_VERSION, DivergenceError, Engine, SceneError

__all__ = ["ENGINE_VERSION", "DivergenceError", "Engine", "SceneError", "make_env"]
__version__ = ENGINE_VERSION


def make_env(scene, robot, **kwargs):
    """A Gymnasium environment around ``robot`` of ``scene`` (``nekton_sim.envs.make_env``)."""
    from nekton_sim.envs import make_env as make

    return make(scene, robot, **kwargs)


try:
    import gymnasium  # noqa: F401
except ImportError:  # the engine works without gymnasium; the environments need it
    pass
else:
    from nekton_sim.envs import register_envs

    register_envs()
