"""Fluid forces of MuJoCo's ellipsoid model on single free bodies, for Nekton's cross-check.

Reads cases from stdin, one per line: rx ry rz vx vy vz wx wy wz blunt slender angular kutta magnus
(semi-axes in m, body-frame linear and angular velocity, the five coefficients); writes one line
per case: fx fy fz tx ty tz, the passive force and torque on the body in its own frame (the body
sits at the origin with identity orientation, so world and body frames agree). Water: density
1000, viscosity 1e-3; no gravity.
"""

import sys

import mujoco
import numpy as np

TEMPLATE = """
<mujoco>
  <option density="1000" viscosity="0.001" gravity="0 0 0" integrator="implicitfast"/>
  <worldbody>
    <body name="b">
      <freejoint/>
      <geom type="ellipsoid" size="{rx} {ry} {rz}" mass="1" fluidshape="ellipsoid"
            fluidcoef="{blunt} {slender} {angular} {kutta} {magnus}"/>
    </body>
  </worldbody>
</mujoco>
"""

for line in sys.stdin:
    values = [float(x) for x in line.split()]
    if len(values) != 14:
        continue
    rx, ry, rz, vx, vy, vz, wx, wy, wz, blunt, slender, angular, kutta, magnus = values
    model = mujoco.MjModel.from_xml_string(TEMPLATE.format(
        rx=rx, ry=ry, rz=rz, blunt=blunt, slender=slender, angular=angular, kutta=kutta, magnus=magnus))
    data = mujoco.MjData(model)
    # Free joint: linear velocity in the world frame, angular velocity in the body frame.
    data.qvel[:] = [vx, vy, vz, wx, wy, wz]
    mujoco.mj_forward(model, data)
    f = data.qfrc_passive
    print(" ".join(repr(float(x)) for x in np.asarray(f[:6])))
