"""Gymnasium's Swimmer in three waters under one open-loop gait at a range of frequencies: MuJoCo
4.0.1 with its inertia-box model (Gymnasium's swimmer.xml, RK4 at 1 ms), Nekton with the same model
(``fluid="mujoco"``) and Nekton with its own drag and implicit added mass (``fluid="nekton"``, the
water a learning user of Nekton gets). Writes ``docs/figures/swimmer_waters.{png,csv}``: the
mean speed and the cost of transport against the gait's frequency.

    python scripts/swimmer_waters.py [--out docs/figures]

The gait: both motors at full torque (150 N m) as sinusoids of frequency f, the second a quarter
period behind the first (a wave running tailward), for 20 s from rest. Speed: the net distance the
body's centre of mass (the three capsules' mean, equal masses) moves over the last 10 s, over 10 s.
Cost of transport: the motors' mean positive power over those 10 s over (m g U), m = 106.81 kg
(three capsules of 35.6047 kg), g = 9.81 m/s^2. Needs nekton_sim, gymnasium, mujoco, matplotlib.
"""

import argparse
import csv
import pathlib
from importlib import resources

import matplotlib
import mujoco
import numpy as np
from swimmer_parity import swimmer_model

from nekton_sim._native import Engine

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MASS, G, SECONDS, DT, SAMPLE = 3 * 35.6047, 9.81, 20.0, 0.001, 0.01
FREQUENCIES = tuple(0.25 * k for k in range(1, 13))


def torques(f, t):
    return np.array([np.sin(2 * np.pi * f * t), np.sin(2 * np.pi * f * t - np.pi / 2)])


def measured(samples):
    """Speed and cost of transport from (t, centre of mass xy, positive power) samples."""
    t, centre, power = (np.array(c) for c in zip(*samples))
    late = t >= SECONDS / 2
    speed = np.linalg.norm(centre[late][-1] - centre[late][0]) / (t[late][-1] - t[late][0])
    return speed, float(np.mean(power[late])) / (MASS * G * speed)


def mujoco_run(f):
    model = swimmer_model()
    model.opt.timestep = DT
    data = mujoco.MjData(model)
    samples, every = [], round(SAMPLE / DT)
    for k in range(round(SECONDS / DT)):
        data.ctrl[:] = torques(f, k * DT)
        mujoco.mj_step(model, data)
        if (k + 1) % every == 0:
            power = float(np.sum(np.maximum(data.qfrc_actuator[3:] * data.qvel[3:], 0.0)))
            samples.append(((k + 1) * DT, data.subtree_com[1][:2].copy(), power))
    return measured(samples)


def nekton_run(f, fluid):
    scene = {"mujoco": "scenes/swimmer_mujoco.ron", "nekton": "scenes/swimmer.ron"}[fluid]
    engine = Engine(str(resources.files("nekton_sim").joinpath(scene)), set={"dt": DT})
    samples, every = [], round(SAMPLE / DT)
    for k in range(round(SECONDS / DT)):
        engine.set_joint_torques("swimmer", 150.0 * torques(f, k * DT))
        engine.step(1)
        if (k + 1) % every == 0:
            joints = engine.joint_states("swimmer")[1:]
            power = float(np.sum(np.maximum(joints[:, 2] * joints[:, 1], 0.0)))
            centre = engine.link_states("swimmer")[:, :2].mean(axis=0)
            samples.append(((k + 1) * DT, centre, power))
    return measured(samples)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("docs/figures"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    runs = {"MuJoCo, inertia box": mujoco_run, "Nekton, inertia box": lambda f: nekton_run(f, "mujoco"),
            "Nekton, own drag + added mass": lambda f: nekton_run(f, "nekton")}
    rows = []
    for f in FREQUENCIES:
        row = [f]
        for run in runs.values():
            row.extend(run(f))
        rows.append(row)
        print(f"f = {f:4.2f} Hz: " + "; ".join(f"{name}: U {row[1 + 2 * i]:.4f} m/s, CoT {row[2 + 2 * i]:.2f}"
                                             for i, name in enumerate(runs)), flush=True)
    with open(args.out / "swimmer_waters.csv", "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(["frequency_hz"] + [f"{n} {q}" for n in runs for q in ("speed_m_s", "cost_of_transport")])
        writer.writerows(rows)
    data = np.array(rows)
    fig, (ax_u, ax_c) = plt.subplots(1, 2, figsize=(10, 4))
    for i, name in enumerate(runs):
        style = "--" if name.startswith("MuJoCo") else "-"
        ax_u.plot(data[:, 0], data[:, 1 + 2 * i], style, marker="o", label=name)
        ax_c.plot(data[:, 0], data[:, 2 + 2 * i], style, marker="o", label=name)
    ax_u.set(xlabel="gait frequency, Hz", ylabel="mean speed over the last 10 s, m/s", title="speed")
    ax_c.set(xlabel="gait frequency, Hz", ylabel="cost of transport P+ / (m g U)", title="cost of transport",
             yscale="log")
    for ax in (ax_u, ax_c):
        ax.grid(alpha=0.3)
    ax_u.legend()
    fig.suptitle("Gymnasium's Swimmer, full-torque travelling wave, in three waters")
    fig.tight_layout()
    fig.savefig(args.out / "swimmer_waters.png", dpi=120)
    print(f"wrote {args.out / 'swimmer_waters.csv'} and {args.out / 'swimmer_waters.png'}")


if __name__ == "__main__":
    main()
