<!--
  Nekton's MJCF of the three-link swimmer of Purcell's problem as Gymnasium's Swimmer-v5 models
  it, written from that model's facts (the facts are listed in docs/import.md; this file is ours):
  three capsules of radius 0.1 m whose cylinders are 1 m long, at density 1000 kg/m^3, in a line
  along x; the root free in the horizontal plane (a slide along x, a slide along y, a hinge about
  z, at the torso body's origin 1 m behind the torso capsule's centre); two hinges about z of
  range +-100 degrees between the capsules, each driven by a motor of gear 150 N m and control
  range -1..1; armature 0.1 on all five joints; water of density 4000 kg/m^3 and viscosity
  0.1 Pa s, MuJoCo's inertia-box model (no geom has a fluidshape); a 10 ms RK4 step, no contacts.
  scenes/swimmer_mjcf.ron imports it; tests/engine/mjcf_import.rs shows that it and Gymnasium's
  own swimmer.xml give the same robot.
-->
<mujoco model="nekton_swimmer">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.01" integrator="RK4" density="4000" viscosity="0.1"/>
  <default>
    <joint armature="0.1"/>
    <geom type="capsule" size="0.1" density="1000" contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="torso">
      <geom name="torso_capsule" fromto="1.5 0 0 0.5 0 0"/>
      <joint name="slider1" type="slide" axis="1 0 0"/>
      <joint name="slider2" type="slide" axis="0 1 0"/>
      <joint name="free_body_rot" type="hinge" axis="0 0 1"/>
      <body name="mid" pos="0.5 0 0">
        <geom name="mid_capsule" fromto="0 0 0 -1 0 0"/>
        <joint name="motor1_rot" type="hinge" axis="0 0 1" range="-100 100"/>
        <body name="back" pos="-1 0 0">
          <geom name="back_capsule" fromto="0 0 0 -1 0 0"/>
          <joint name="motor2_rot" type="hinge" axis="0 0 1" range="-100 100"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="motor1" joint="motor1_rot" gear="150" ctrlrange="-1 1"/>
    <motor name="motor2" joint="motor2_rot" gear="150" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
