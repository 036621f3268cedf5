<?xml version="1.0"?>
<!--
  A four-link snake robot written for Nekton's URDF import (scenes/snake_urdf.ron; no published
  robot): four solid cylinders of radius 0.03 m and length 0.2 m along x, each with its frame at
  its front end (the joint to the link ahead), its centre of mass and shape 0.1 m behind it; mass
  rho pi r^2 L = 1000 x pi x 0.03^2 x 0.2 = 0.565487 kg (neutral in fresh water), moments about
  its centre m r^2 / 2 = 2.54469e-4 kg m^2 along the axis and m (3 r^2 + L^2) / 12 =
  2.01219e-3 kg m^2 across; three yaw joints (about z) of range +-60 degrees and effort 2 N m.
-->
<robot name="snake">
  <link name="head">
    <inertial>
      <origin xyz="-0.1 0 0" rpy="0 0 0"/>
      <mass value="0.565487"/>
      <inertia ixx="2.54469e-4" ixy="0" ixz="0" iyy="2.01219e-3" iyz="0" izz="2.01219e-3"/>
    </inertial>
    <collision>
      <origin xyz="-0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="seg1">
    <inertial>
      <origin xyz="-0.1 0 0" rpy="0 0 0"/>
      <mass value="0.565487"/>
      <inertia ixx="2.54469e-4" ixy="0" ixz="0" iyy="2.01219e-3" iyz="0" izz="2.01219e-3"/>
    </inertial>
    <collision>
      <origin xyz="-0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="seg2">
    <inertial>
      <origin xyz="-0.1 0 0" rpy="0 0 0"/>
      <mass value="0.565487"/>
      <inertia ixx="2.54469e-4" ixy="0" ixz="0" iyy="2.01219e-3" iyz="0" izz="2.01219e-3"/>
    </inertial>
    <collision>
      <origin xyz="-0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="tail">
    <inertial>
      <origin xyz="-0.1 0 0" rpy="0 0 0"/>
      <mass value="0.565487"/>
      <inertia ixx="2.54469e-4" ixy="0" ixz="0" iyy="2.01219e-3" iyz="0" izz="2.01219e-3"/>
    </inertial>
    <collision>
      <origin xyz="-0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="head"/>
    <child link="seg1"/>
    <origin xyz="-0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471976" upper="1.0471976" effort="2.0" velocity="5.0"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="seg1"/>
    <child link="seg2"/>
    <origin xyz="-0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471976" upper="1.0471976" effort="2.0" velocity="5.0"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="seg2"/>
    <child link="tail"/>
    <origin xyz="-0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471976" upper="1.0471976" effort="2.0" velocity="5.0"/>
  </joint>
</robot>
