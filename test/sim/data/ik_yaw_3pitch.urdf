<?xml version="1.0"?>
<!--
  Inverse-kinematics test arm (test/sim/model/arm_kinematics_test.cpp): a continuous yaw joint and
  three parallel pitch joints (one redundant degree of freedom for a position goal), hung below
  the base on a tilted mount. Pointing along the mount's -z at q = 0: links of 0.3, 0.1 and 0.08
  (the tool point (0, 0, -0.08) in link_4) from pitch_1's origin (the shoulder, on the yaw axis),
  so the tool reaches 0.12 .. 0.48 m from the shoulder with the limits ignored. Pitch limits of
  +-2 rad (pitch_1) keep the arm from pointing along the mount's +z.
-->
<robot name="ik_yaw_3pitch">
  <link name="base">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="base"/>
    <child link="mount_link"/>
    <origin xyz="0.05 -0.02 -0.04" rpy="0.1 -0.15 0.3"/>
  </joint>
  <link name="mount_link"/>
  <joint name="yaw" type="continuous">
    <parent link="mount_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link_1">
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="pitch_1" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="3"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="pitch_2" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="5" velocity="3"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.00005"/>
    </inertial>
  </link>
  <joint name="pitch_3" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="5" velocity="3"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00002"/>
    </inertial>
  </link>
</robot>
