"""MuJoCo's run of an MJCF swimmer under an open-loop control, for Nekton's parity test.

Usage: mujoco_swimmer_run.py XML DURATION AMPLITUDE FREQUENCY LAG_DEG RAMP DT [DT ...]

Loads the model (Gymnasium's Swimmer-v5 asset, as the test passes it) with MuJoCo 4.0.1 and, at
each timestep given (the file's own integrator, RK4 for the Swimmer), drives its two actuators
with the control Nekton's `PhaseLag` gait gives two driven joints:
`u_i(t) = s(t) A sin(2 pi f t - (i - 1) lag)`, `s` the smoothstep `3x^2 - 2x^3` of `x = t / RAMP`
(`nekton_gait::ramp::smoothstep`), set before each step from the step's start time
(MuJoCo's convention; Nekton evaluates a gait at the step's end, a difference that vanishes as
the step shrinks). Writes one JSON object: for each timestep, the torso capsule's head (the body
point (1.5, 0, 0)) at the start and every 0.1 s, the largest joint angle, and the centre of mass of the whole
robot at half the duration and at the end.
"""

import json
import math
import sys

import mujoco
import numpy as np


def control(t, amplitude, frequency, lag, ramp_time):
    x = min(max(t / ramp_time, 0.0), 1.0)
    ramp = x * x * (3.0 - 2.0 * x)
    w = 2.0 * math.pi * frequency * t
    return [ramp * amplitude * math.sin(w), ramp * amplitude * math.sin(w - lag)]


def run(path, duration, amplitude, frequency, lag, ramp_time, dt):
    model = mujoco.MjModel.from_xml_path(path)
    model.opt.timestep = dt
    data = mujoco.MjData(model)
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    steps = int(round(duration / dt))
    every = int(round(0.1 / dt))
    mujoco.mj_forward(model, data)

    def head():
        point = data.xpos[torso] + data.xmat[torso].reshape(3, 3) @ np.array([1.5, 0.0, 0.0])
        return [float(point[0]), float(point[1])]

    heads, largest, com_mid = [head()], 0.0, None
    for k in range(steps):
        data.ctrl[:] = control(data.time, amplitude, frequency, lag, ramp_time)
        mujoco.mj_step(model, data)
        largest = max(largest, float(np.max(np.abs(data.qpos[3:]))))
        if (k + 1) % every == 0:
            heads.append(head())
        if k + 1 == steps // 2:
            com_mid = data.subtree_com[torso][:2].tolist()
    return {
        "dt": dt,
        "heads": heads,
        "largest_joint_angle": largest,
        "com_mid": com_mid,
        "com_end": data.subtree_com[torso][:2].tolist(),
    }


def main():
    path = sys.argv[1]
    duration, amplitude, frequency, lag, ramp_time = (float(x) for x in sys.argv[2:7])
    lag = math.radians(lag)
    runs = [run(path, duration, amplitude, frequency, lag, ramp_time, float(dt)) for dt in sys.argv[7:]]
    json.dump({"mujoco": mujoco.__version__, "runs": runs}, sys.stdout)


if __name__ == "__main__":
    main()
