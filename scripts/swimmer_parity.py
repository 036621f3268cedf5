"""Gymnasium's Swimmer in MuJoCo's water, MuJoCo 4.0.1 against Nekton (``fluid="mujoco"``), under one
open-loop torque sequence: each engine at a ladder of time steps, so that converged solutions are
compared and each engine's own dt error is seen.

    python scripts/swimmer_parity.py [--amplitude 1.0] [--seconds 10] [--no-root-armature]

Actions: two sinusoids of 0.5 Hz a quarter period apart, times the amplitude (x 150 N m), held for
each env step of 0.04 s, from rest. MuJoCo: Gymnasium's swimmer.xml from the installed package,
RK4, at 10, 5, 2.5 and 1 ms (the last is the reference); ``--no-root-armature`` zeroes the root's
three armatures, which Nekton's planar mount does not model. Nekton: the package's
``scenes/swimmer_mujoco.ron`` at 4, 2, 1, 0.5 and 0.25 ms. Prints, per run, the torso's end, its
mean forward speed (x travelled over the time) and the largest distance of its path from the
reference's, over the reference's path length. Needs nekton_sim, gymnasium and mujoco installed.
"""

import argparse
import os
from importlib import resources

import gymnasium
import mujoco
import numpy as np

from nekton_sim._native import Engine
from nekton_sim.envs.swimmer_state import qpos_qvel

ENV_DT = 0.04


def actions(amplitude, seconds):
    t = np.arange(round(seconds / ENV_DT)) * ENV_DT
    return amplitude * np.stack([np.sin(np.pi * t), np.sin(np.pi * t - np.pi / 2)], axis=1)


def swimmer_model():
    """Gymnasium's Swimmer-v5 asset, read from the installed gymnasium package."""
    return mujoco.MjModel.from_xml_path(
        os.path.join(os.path.dirname(gymnasium.__file__), "envs", "mujoco", "assets", "swimmer.xml"))


def mujoco_path(sequence, dt, root_armature):
    model = swimmer_model()
    model.opt.timestep = dt
    if not root_armature:
        model.dof_armature[:3] = 0.0
    data = mujoco.MjData(model)
    path = []
    for action in sequence:
        data.ctrl[:] = action
        for _ in range(round(ENV_DT / dt)):
            mujoco.mj_step(model, data)
        path.append(data.qpos[:3].copy())
    return np.array(path)


def nekton_path(sequence, dt):
    engine = Engine(str(resources.files("nekton_sim").joinpath("scenes/swimmer_mujoco.ron")), set={"dt": dt})
    path = []
    for action in sequence:
        engine.set_joint_torques("swimmer", 150.0 * action)
        engine.step(round(ENV_DT / dt))
        qpos, _ = qpos_qvel(engine.link_states("swimmer")[0], engine.joint_states("swimmer"))
        # Nekton's scene puts the torso's frame at x = -1 (its capsule's centre at 0); MuJoCo's at 0.
        path.append(qpos[:3] + np.array([1.0, 0.0, 0.0]))
    return np.array(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--amplitude", type=float, default=1.0)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--no-root-armature", action="store_true")
    args = parser.parse_args()
    if not (np.isfinite(args.amplitude) and 0 < args.amplitude <= 1):
        parser.error(f"--amplitude: expected a number in (0, 1], got {args.amplitude}")
    if not (np.isfinite(args.seconds) and ENV_DT <= args.seconds <= 100):
        parser.error(f"--seconds: expected {ENV_DT} to 100, got {args.seconds}")
    sequence = actions(args.amplitude, args.seconds)
    runs = {("MuJoCo", dt): mujoco_path(sequence, dt, not args.no_root_armature) for dt in (0.01, 0.005, 0.0025, 0.001)}
    runs.update({("Nekton", dt): nekton_path(sequence, dt) for dt in (0.004, 0.002, 0.001, 0.0005, 0.00025)})
    reference = runs["MuJoCo", 0.001]
    length = float(np.sum(np.linalg.norm(np.diff(reference[:, :2], axis=0), axis=1)))
    seconds = len(sequence) * ENV_DT
    print(f"reference: MuJoCo at 1 ms, path {length:.4f} m, mean forward speed {reference[-1, 0] / seconds:.5f} m/s")
    for (engine, dt), path in runs.items():
        deviation = np.max(np.linalg.norm(path[:, :2] - reference[:, :2], axis=1)) / length
        speed = path[-1, 0] / seconds
        print(f"{engine:6s} dt {dt * 1000:5.2f} ms: end ({path[-1, 0]:+.4f}, {path[-1, 1]:+.4f}) m, yaw {path[-1, 2]:+.4f}; "
              f"mean forward speed {speed:.5f} m/s ({(speed / (reference[-1, 0] / seconds) - 1) * 100:+.1f} %); "
              f"largest distance from the reference path {deviation * 100:.2f} % of its length")


if __name__ == "__main__":
    main()
