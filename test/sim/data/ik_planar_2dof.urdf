<?xml version="1.0"?>
<!--
  Inverse-kinematics test arm (test/sim/model/arm_kinematics_test.cpp): two parallel pitch joints, so
  the tool reaches a surface only, the plane y = 0.04 of the root frame. The shoulder (joint_1's
  origin) is at (0, 0.04, 0.2); the links are 0.25 and 0.2 long (the tool point (0.2, 0, 0) in
  link_2), so the tool reaches 0.05 .. 0.45 m from the shoulder with the limits ignored. Near the
  inner edge the elbow folds by more than its 2.6 rad limit.
-->
<robot name="ik_planar_2dof">
  <link name="base">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base"/>
    <child link="link_1"/>
    <origin xyz="0 0.04 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="3"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="5" velocity="3"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
</robot>
