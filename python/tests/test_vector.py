"""The vector Swimmer: N copies in one call, bit for bit N single Swimmers with Gymnasium's
next-step autoreset."""

import gymnasium
import numpy as np
import pytest

import nekton_sim  # noqa: F401  (registers the environments)
from nekton_sim.envs import SwimmerEnv, SwimmerVectorEnv


@pytest.mark.parametrize("fluid", ["nekton", "mujoco"])
def test_the_vector_swimmer_is_n_single_swimmers_bit_for_bit(fluid):
    n, steps, limit = 3, 12, 5
    actions = np.random.default_rng(0).uniform(-1.5, 1.5, (steps, n, 2))
    vector = SwimmerVectorEnv(n, fluid=fluid, max_episode_steps=limit)
    observations, _ = vector.reset(seed=5)
    singles = [SwimmerEnv(fluid=fluid) for _ in range(n)]
    expected = [env.reset(seed=5 + i)[0] for i, env in enumerate(singles)]
    assert observations.tobytes() == np.stack(expected).tobytes()
    ended, elapsed = [False] * n, [0] * n
    for k in range(steps):
        observations, rewards, terminated, truncated, _ = vector.step(actions[k])
        for i, env in enumerate(singles):
            if ended[i]:
                observation, reward = env.reset()[0], 0.0
                ended[i], elapsed[i] = False, 0
            else:
                observation, reward, *_ = env.step(actions[k, i])
                elapsed[i] += 1
                ended[i] = elapsed[i] >= limit
            assert observations[i].tobytes() == observation.tobytes(), (k, i)
            assert rewards[i] == reward, (k, i)
            assert (bool(terminated[i]), bool(truncated[i])) == (False, ended[i]), (k, i)


def test_make_vec_gives_the_batch_and_refuses_a_wrong_shape():
    vector = gymnasium.make_vec("nekton/Swimmer-v0", num_envs=4, vectorization_mode="vector_entry_point")
    observations, infos = vector.reset(seed=1)
    assert observations.shape == (4, 8) and observations.dtype == np.float64
    assert infos["x_position"].shape == (4,)
    observations, rewards, *_ = vector.step(np.zeros((4, 2)))
    assert rewards.shape == (4,)
    with pytest.raises(ValueError, match=r"expected shape \(4, 2\)"):
        vector.step(np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"action\[0\]: expected a finite number, got inf"):
        vector.step(np.array([[np.inf, 0.0]] * 4))


def test_a_batch_and_its_env_refuse_what_they_cannot_take(scene):
    from nekton_sim._native import Batch

    for copies in (0, 4097):
        with pytest.raises(ValueError, match=r"copies: expected 1 to 4096"):
            Batch(scene("tests/scenes/held_commands.ron"), copies)
    batch = Batch(scene("tests/scenes/held_commands.ron"), 2)
    with pytest.raises(ValueError, match=r"active: expected 2 flags, got 3"):
        batch.step(1, np.array([True, True, False]))
    with pytest.raises(ValueError, match=r"copy 2: expected 0 to 1"):
        batch.reset(2)
    with pytest.raises(ValueError, match=r"torques\[1, 0\]: expected a finite number, got NaN"):
        batch.set_joint_torques("motor", np.array([[0.0], [np.nan]]))
    with pytest.raises(ValueError, match="max_episode_steps: expected a whole number >= 1"):
        SwimmerVectorEnv(2, max_episode_steps=0)
    with pytest.raises(ValueError, match="reset_noise_scale: expected a finite number >= 0"):
        SwimmerVectorEnv(2, reset_noise_scale=-0.1)
