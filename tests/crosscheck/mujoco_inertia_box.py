"""MuJoCo's inertia-box fluid forces (its `qfrc_fluid`) on given states, for Nekton's cross-check.

Two models: Gymnasium's Swimmer-v5 asset (`swimmer.xml`, read from the installed gymnasium
package: three capsules in water of density 4000 and viscosity 0.1, no wind) and a tilted brick on
a free joint, its centre of mass off its body's origin, in a wind (below). Each at a few states
drawn from a seeded generator. Writes one JSON object: for each case, the water (density,
viscosity, wind), MuJoCo's `qfrc_fluid`, and for each body with mass its mass, principal moments,
principal frame (`ximat`, row-major), the world-frame velocity and angular velocity of its centre
of mass (`mj_objectVelocity`, not local), and the Jacobians of that point (`mj_jac`), so that
Nekton's test can put its own inertia-box wrench through them and compare.
"""

import json
import os

import gymnasium
import mujoco
import numpy as np

BRICK = """
<mujoco>
  <option density="1025" viscosity="0.0011" wind="0.3 -0.2 0.1" gravity="0 0 0"/>
  <worldbody>
    <body name="brick" pos="0.1 0.2 0.3" euler="10 20 30">
      <freejoint/>
      <geom type="box" size="0.3 0.12 0.05" pos="0.05 -0.02 0.01" euler="5 0 15" density="800"/>
      <geom type="sphere" size="0.06" pos="-0.2 0.05 0.0" density="2000"/>
    </body>
  </worldbody>
</mujoco>
"""


def case(model, data):
    """The water, MuJoCo's fluid force, and what Nekton needs of each body."""
    mujoco.mj_forward(model, data)
    bodies = []
    for b in range(1, model.nbody):
        velocity = np.zeros(6)
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, b, velocity, 0)
        jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
        mujoco.mj_jac(model, data, jacp, jacr, data.xipos[b], b)
        bodies.append({
            "mass": float(model.body_mass[b]),
            "inertia": model.body_inertia[b].tolist(),
            "ximat": data.ximat[b].tolist(),
            "angular": velocity[:3].tolist(),
            "linear": velocity[3:].tolist(),
            "jacp": jacp.tolist(),
            "jacr": jacr.tolist(),
        })
    return {
        "density": float(model.opt.density),
        "viscosity": float(model.opt.viscosity),
        "wind": model.opt.wind.tolist(),
        "qfrc_fluid": data.qfrc_fluid.tolist(),
        "bodies": bodies,
    }


def main():
    swimmer = os.path.join(os.path.dirname(gymnasium.__file__), "envs", "mujoco", "assets", "swimmer.xml")
    rng = np.random.default_rng(20261224)
    cases = []
    for model in (mujoco.MjModel.from_xml_path(swimmer), mujoco.MjModel.from_xml_string(BRICK)):
        data = mujoco.MjData(model)
        for _ in range(4):
            mujoco.mj_resetData(model, data)
            data.qpos[:] += rng.uniform(-0.8, 0.8, model.nq)
            if model.nq == 7:
                data.qpos[3:] /= np.linalg.norm(data.qpos[3:])
            data.qvel[:] = rng.uniform(-2.0, 2.0, model.nv)
            cases.append(case(model, data))
    print(json.dumps({"cases": cases}))


if __name__ == "__main__":
    main()
