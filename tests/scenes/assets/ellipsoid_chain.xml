<!--
  Two ellipsoids on a hinge, each with MuJoCo's ellipsoid fluid model (fluidshape="ellipsoid",
  MuJoCo's default coefficients), the root free in the horizontal plane, the hinge on a position
  actuator of kp 0.2 N m/rad: the cross-check's ellipsoids as an MJCF chain
  (tests/scenes/ellipsoid_chain_mjcf.ron, tests/engine/mjcf_import.rs). No damping, so that the
  two engines' servos are the same law (Nekton's servo damps toward the gait's target rate,
  MuJoCo's position actuator toward rest: docs/import.md).
-->
<mujoco model="ellipsoid_chain">
  <option density="1000" viscosity="0.001" integrator="RK4" timestep="0.002"/>
  <default>
    <geom type="ellipsoid" density="1000" contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="head">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="turn" type="hinge" axis="0 0 1"/>
      <geom name="head_geom" size="0.1 0.03 0.02" fluidshape="ellipsoid"/>
      <body name="tail" pos="-0.1 0 0">
        <joint name="j" type="hinge" axis="0 0 1" range="-90 90"/>
        <geom name="tail_geom" pos="-0.08 0 0" size="0.08 0.02 0.04" fluidshape="ellipsoid"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="m" joint="j" kp="0.2"/>
  </actuator>
</mujoco>
