"""MuJoCo's run of an MJCF chain with one driven joint, for Nekton's ellipsoid-model parity test.

Usage: mujoco_chain_run.py XML BODY DURATION AMPLITUDE FREQUENCY RAMP DT [DT ...]

Loads the model with MuJoCo 4.0.1 and, at each timestep given (the file's own integrator), sets
its one actuator's control to the target Nekton's `PhaseLag` gait gives one driven joint:
`u(t) = s(t) A sin(2 pi f t)`, `s` the smoothstep `3x^2 - 2x^3` of `x = t / RAMP`, from the step's
start time. Writes one JSON object: for each timestep, BODY's position (x, y) at the start and
every 0.1 s, and the joint's largest angle.
"""

import json
import math
import sys

import mujoco
import numpy as np


def run(path, body_name, duration, amplitude, frequency, ramp_time, dt):
    model = mujoco.MjModel.from_xml_path(path)
    model.opt.timestep = dt
    data = mujoco.MjData(model)
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body_name)
    mujoco.mj_forward(model, data)
    points = [[float(data.xipos[body][0]), float(data.xipos[body][1])]]
    steps, every, largest = int(round(duration / dt)), int(round(0.1 / dt)), 0.0
    for k in range(steps):
        x = min(max(data.time / ramp_time, 0.0), 1.0)
        data.ctrl[:] = [x * x * (3.0 - 2.0 * x) * amplitude * math.sin(2.0 * math.pi * frequency * data.time)]
        mujoco.mj_step(model, data)
        largest = max(largest, float(np.max(np.abs(data.qpos[3:]))))
        if (k + 1) % every == 0:
            points.append([float(data.xipos[body][0]), float(data.xipos[body][1])])
    return {"dt": dt, "points": points, "largest_joint_angle": largest}


def main():
    path, body = sys.argv[1], sys.argv[2]
    duration, amplitude, frequency, ramp_time = (float(x) for x in sys.argv[3:7])
    runs = [run(path, body, duration, amplitude, frequency, ramp_time, float(dt)) for dt in sys.argv[7:]]
    json.dump({"mujoco": mujoco.__version__, "runs": runs}, sys.stdout)


if __name__ == "__main__":
    main()
