<?xml version="1.0"?>
<!--
  Inverse-kinematics test arm (test/sim/model/arm_kinematics_test.cpp): yaw, pitch and a telescoping
  prismatic joint (a spherical R-R-P arm). The shoulder (pitch's origin) is on the yaw axis; the
  telescope slides along link_2's x axis, 0.1 .. 0.35 m, and the tool point is 0.05 m beyond the
  telescope link's origin, so the tool reaches 0.15 .. 0.4 m from the shoulder within the limits.
  The pitch axis is tilted about x by 0.2 rad.
-->
<robot name="ik_rrp">
  <link name="base">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="base"/>
    <child link="link_1"/>
    <origin xyz="0.02 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="3"/>
  </joint>
  <link name="link_1">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="pitch" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.06" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="3"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="telescope" type="prismatic">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.1" upper="0.35" effort="50" velocity="0.5"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="-0.05 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
</robot>
