<?xml version="1.0"?>
<!-- A two-joint arm written the way Franka- and UR-style files are: a root link with mass 0 (the
     robot is bolted down), a massless flange link (mass 0, zero inertia) on a fixed joint after
     the last revolute joint, and a hand with mass fixed to the flange. Test data of
     test/sim/model/urdf_model_test.cpp and test/sim/model/robot_test.cpp; the numbers are made up. -->
<robot name="arm_massless_flange">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <collision>
      <geometry><box size="0.12 0.12 0.04"/></geometry>
    </collision>
  </link>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0041" ixy="0" ixz="0" iyy="0.0043" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="20" velocity="2.2"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="12" velocity="2.5"/>
  </joint>

  <link name="flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="forearm_flange" type="fixed">
    <parent link="forearm"/>
    <child link="flange"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
  </joint>

  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="flange_hand" type="fixed">
    <parent link="flange"/>
    <child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.785398163397"/>
  </joint>
</robot>
