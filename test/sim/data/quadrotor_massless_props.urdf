<?xml version="1.0"?>
<!-- A 32 g quadrotor written the way PyBullet-style files (gym-pybullet-drones' cf2x.urdf) are:
     the body carries all the mass; each propeller is a massless link (mass 0, zero inertia) on a
     fixed joint at the body origin, with the propeller's hub in its inertial origin; a massless
     centre-of-mass marker link; a <properties> element the simulator ignores; visual meshes
     through package:// (visuals are not read). Test data of test/sim/model/urdf_model_test.cpp and
     test/sim/model/robot_test.cpp; the numbers are made up for the test. -->
<robot name="quadrotor_massless_props">
  <properties arm="0.044" kf="3.0e-10" km="7.5e-12" thrust2weight="2.5" max_speed_kmh="25"/>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.032"/>
      <inertia ixx="1.6e-5" ixy="0" ixz="0" iyy="1.7e-5" iyz="0" izz="2.9e-5"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://quadrotor_description/meshes/body.dae" scale="1 1 1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.022"/></geometry>
    </collision>
  </link>

  <link name="prop0_link">
    <inertial>
      <origin xyz="0.031 -0.031 0.005" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="prop0_joint" type="fixed">
    <parent link="base_link"/>
    <child link="prop0_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="prop1_link">
    <inertial>
      <origin xyz="-0.031 -0.031 0.005" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="prop1_joint" type="fixed">
    <parent link="base_link"/>
    <child link="prop1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="prop2_link">
    <inertial>
      <origin xyz="-0.031 0.031 0.005" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="prop2_joint" type="fixed">
    <parent link="base_link"/>
    <child link="prop2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="prop3_link">
    <inertial>
      <origin xyz="0.031 0.031 0.005" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="prop3_joint" type="fixed">
    <parent link="base_link"/>
    <child link="prop3_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="center_of_mass_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="center_of_mass_joint" type="fixed">
    <parent link="base_link"/>
    <child link="center_of_mass_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
