"""The Gymnasium environments: Gymnasium's own checker, Swimmer-v5's interface, seeded
determinism, and bad actions."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import nekton_sim as nekton
from nekton_sim._native import shipped_scene
from nekton_sim.envs import SwimmerEnv

#: Swimmer-v5's ``info`` keys (gymnasium/envs/mujoco/swimmer_v5.py).
SWIMMER_V5_INFO = ["x_position", "y_position", "distance_from_origin", "x_velocity", "y_velocity",
                   "reward_forward", "reward_ctrl"]


def test_the_swimmer_passes_gymnasiums_checker():
    check_env(SwimmerEnv(), skip_render_check=True)
    check_env(SwimmerEnv(exclude_current_positions_from_observation=False), skip_render_check=True)
    check_env(SwimmerEnv(fluid="mujoco"), skip_render_check=True)


def test_the_waters_differ_and_mujocos_has_no_added_mass():
    # The same torques from rest: in MuJoCo's water (no added mass) the body is lighter across its
    # axis, so the first step bends it further than in Nekton's (added mass ~ rho pi r^2 per metre
    # across each capsule: 126 kg/m^3 x 1 m against 35.6 kg of capsule).
    bent = {}
    for fluid in ("nekton", "mujoco"):
        env = SwimmerEnv(fluid=fluid, reset_noise_scale=0.0)
        env.reset(seed=0)
        observation, *_ = env.step(np.array([1.0, -0.5]))
        bent[fluid] = observation[1]
    assert bent["mujoco"] > 2.0 * bent["nekton"] > 0.0, bent


def test_the_swimmer_has_swimmer_v5s_interface():
    env = gymnasium.make("nekton/Swimmer-v0", forward_reward_weight=2.0, ctrl_cost_weight=1e-3, reset_noise_scale=0.05)
    assert env.spec.max_episode_steps == 1000
    assert env.action_space == gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)
    assert env.observation_space.shape == (8,) and env.observation_space.dtype == np.float64
    observation, info = env.reset(seed=3)
    assert sorted(info) == sorted(SWIMMER_V5_INFO)
    observation, reward, terminated, truncated, info = env.step(np.array([0.5, -0.5]))
    assert sorted(info) == sorted(SWIMMER_V5_INFO)
    assert (terminated, truncated) == (False, False)
    # The reward is Swimmer-v5's: the forward term plus the control cost, 1e-3 (0.25 + 0.25).
    assert info["reward_ctrl"] == pytest.approx(-5e-4)
    assert reward == pytest.approx(info["reward_forward"] + info["reward_ctrl"])
    assert info["reward_forward"] == pytest.approx(2.0 * info["x_velocity"])
    assert env.unwrapped.dt == pytest.approx(0.04)


def rollout(env, seed, steps=50):
    observation, _ = env.reset(seed=seed)
    out = [observation]
    for k in range(steps):
        phase = 2 * np.pi * k * env.unwrapped.dt
        observation, *_ = env.step(np.array([np.sin(phase), np.sin(phase - 1.0)]))
        out.append(observation)
    return np.array(out)


def test_the_swimmers_reset_noise_moves_every_qpos_and_qvel_as_swimmer_v5s():
    env = SwimmerEnv(reset_noise_scale=0.1, exclude_current_positions_from_observation=False)
    observation, _ = env.reset(seed=4)
    # qpos (x, y, root angle, two joint angles) then qvel: x is the torso frame's, 1 m behind
    # the torso capsule's centre at the origin; everything else starts at 0 without noise.
    # Nekton moves the capsule's centre, so the frame's x, y also take the root's turn times that
    # 1 m lever (0.1 more at most); it sets the frame moving (the planar mount's point).
    moved = observation - np.array([-1.0] + [0.0] * 9)
    bound = np.array([0.2, 0.2, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]) + 1e-6
    assert np.all(moved != 0.0) and np.all(np.abs(moved) <= bound), moved
    with pytest.raises(ValueError, match="reset_noise_scale: expected at most pi/2"):
        SwimmerEnv(reset_noise_scale=2.0)


def test_a_seeded_episode_repeats_bit_for_bit():
    # A whole episode, 1000 steps, its reset noise and joints riding their ends included.
    a = rollout(SwimmerEnv(), seed=11, steps=1000)
    b = rollout(SwimmerEnv(), seed=11, steps=1000)
    c = rollout(SwimmerEnv(), seed=12, steps=1000)
    assert a.tobytes() == b.tobytes()
    assert a.tobytes() != c.tobytes()


def test_bad_actions_are_refused_and_out_of_range_ones_clipped():
    env = SwimmerEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action\[1\]: expected a finite number, got nan"):
        env.step(np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match=r"expected shape \(2,\)"):
        env.step(np.array([0.0, 0.0, 0.0]))
    clipped, wide = SwimmerEnv(), SwimmerEnv()
    clipped.reset(seed=5)
    wide.reset(seed=5)
    assert clipped.step(np.array([1.0, -1.0]))[0].tobytes() == wide.step(np.array([7.0, -3.0]))[0].tobytes()
    with pytest.raises(ValueError, match=r"fluid='sea': expected one of \('nekton', 'mujoco'\)"):
        SwimmerEnv(fluid="sea")


def test_a_lab_scene_as_an_env_and_a_divergence_it_can_reset_after(scene):
    env = nekton.make_env(scene("tests/scenes/held_commands.ron"), "motor", action="torques", action_scale=1e-3,
                          observation=["joint_angles", "joint_rates"], control_dt=0.01)
    check_env(env, skip_render_check=True)
    env.reset(seed=0)
    for _ in range(10):
        observation, *_ = env.step(np.array([1e-3]))
    # 0.1 s at alpha = tau / I = 10 rad/s^2: qd = 1.0 rad/s (tests/scenes/held_commands.ron).
    assert observation[1] == pytest.approx(1.0, abs=1e-3)
    diverging = nekton.make_env(scene("tests/scenes/diverging.ron"), "rocket", observation=["root_velocity"],
                                control_dt=0.01)
    diverging.reset(seed=0)
    with pytest.raises(nekton.DivergenceError, match="robot `rocket`"):
        diverging.step(np.zeros(0))
    observation, _ = diverging.reset(seed=0)
    assert observation[0] == 0.0


def test_the_fish_passes_gymnasiums_checker():
    env = gymnasium.make("nekton/Fish-v0")
    check_env(env.unwrapped, skip_render_check=True)
    assert env.spec.max_episode_steps == 1000


def test_the_fish_rewards_speed_less_power_over_weight():
    env = gymnasium.make("nekton/Fish-v0").unwrapped
    env.reset(seed=0)
    for k in range(25):
        phase = 2 * np.pi * k * 0.02
        _, reward, *_ = env.step(np.array([np.sin(phase), np.sin(phase - 1.0), np.sin(phase - 2.0)]))
    engine = env.engine
    joints = engine.joint_states("fish000")
    power = np.sum(np.maximum(joints[:, 2] * joints[:, 1], 0.0))
    # u - P+ / (m g), with the fish's dry mass and standard gravity (9.80665 m/s^2).
    expected = engine.link_states("fish000")[0, 7] - power / (engine.dry_mass("fish000") * 9.80665)
    assert reward == pytest.approx(expected)


def test_a_shipped_scene_unknown_is_named():
    with pytest.raises(KeyError, match="no shipped scene scenes/nope.ron; there are scenes/p000"):
        nekton._native.shipped_scene("scenes/nope.ron")


def test_make_env_refuses_what_it_cannot_take(scene):
    path = scene("tests/scenes/held_commands.ron")
    with pytest.raises(ValueError, match=r"action='speeds': expected one of \('torques', 'targets'\)"):
        nekton.make_env(path, "motor", action="speeds")
    with pytest.raises(ValueError, match="observation: no entry 'tail_angle'; the entries are root_position"):
        nekton.make_env(path, "motor", observation=["tail_angle"])
    with pytest.raises(ValueError, match="action_scale: expected a positive finite number"):
        nekton.make_env(path, "motor", action_scale=float("inf"))
    with pytest.raises(ValueError, match="control_dt: expected a whole number of the scene's steps"):
        nekton.make_env(path, "motor", control_dt=0.00015)
    with pytest.raises(KeyError, match="robot `eel` is not in the scene"):
        nekton.make_env(path, "eel")
    with pytest.raises(ValueError, match="reward=3: expected 'forward_speed' or a function"):
        nekton.make_env(path, "motor", reward=3)


#: The characteristic stroke of scenes/p004_sealion.ron (its Tables gait: time s, angle deg).
STROKE = {
    "roll": [(0.0, 0.0), (0.36, 90.0), (0.651, 90.0), (1.011, 45.0), (1.041, 45.0), (1.401, 0.0), (3.0, 0.0)],
    "yaw": [(0.0, 0.0), (0.92, 100.0), (1.07, 100.0), (1.46, 0.0), (3.0, 0.0)],
    "pitch": [(0.0, 0.0), (0.80, 0.0), (1.16, 83.0), (2.64, 83.0), (3.0, 0.0)],
}
#: Each track's sign on the left and the right flipper (the scene's scales).
SIGNS = {"pitch": (-1.0, 1.0), "yaw": (1.0, -1.0), "roll": (-1.0, 1.0)}


def stroke_action(t):
    """The stroke's six targets at time t, as SeaLion-v0's actions (over 100 degrees)."""
    angle = {k: np.interp(t % 3.0, *zip(*rows)) for k, rows in STROKE.items()}
    left = [SIGNS[k][0] * angle[k] for k in ("pitch", "yaw", "roll")]
    right = [SIGNS[k][1] * angle[k] for k in ("pitch", "yaw", "roll")]
    return np.array(left + right) / 100.0


def test_the_sea_lion_passes_gymnasiums_checker():
    env = gymnasium.make("nekton/SeaLion-v0")
    check_env(env.unwrapped, skip_render_check=True)
    assert env.spec.max_episode_steps == 200
    assert env.action_space == gymnasium.spaces.Box(-1.0, 1.0, (6,), np.float32)


def test_the_sea_lion_swims_its_stroke_as_the_scene_does():
    # The stroke sampled every 0.05 s as actions swims exactly as the engine does with the same
    # targets held step by step (order, signs, scale and reward of the env), and close to the
    # scene's own gait: the first-order hold cuts the stroke's corners (they fall between samples)
    # and holds the target rate at 0, so the servos' damping pulls against the stroke a little
    # (3.7 % less travel, measured; 5 % allowed).
    env = gymnasium.make("nekton/SeaLion-v0").unwrapped
    env.reset(seed=0)
    travel = sum(env.step(stroke_action(0.05 * (k + 1)))[1] for k in range(180))
    held = nekton.Engine(shipped_scene("scenes/p004_sealion.ron"))
    driven = list(held.driven_joints("seamour"))
    flippers = [driven.index(j) for j in ("fore_left_pitch", "fore_left_yaw", "fore_left_roll", "fore_right_pitch",
                                          "fore_right_yaw", "fore_right_roll")]
    start, previous = held.link_states("seamour")[0, 0], np.zeros(len(driven))
    for k in range(180):
        target = np.zeros(len(driven))
        target[flippers] = np.deg2rad(100.0) * stroke_action(0.05 * (k + 1))
        for s in range(1, 51):
            held.set_joint_targets("seamour", previous + (target - previous) * (s / 50))
            held.step(1)
        previous = target
    assert travel == held.link_states("seamour")[0, 0] - start
    scene = nekton.Engine(shipped_scene("scenes/p004_sealion.ron"))
    scene.step(9000)
    gait = scene.link_states("seamour")[0, 0] - start
    assert gait > 1.0, gait
    assert travel == pytest.approx(gait, rel=0.05), (travel, gait)
