<?xml version="1.0"?>
<!-- Bad-input case: massless props on origin-less fixed joints, their positions in the inertial origins; the vehicle file reads the link origins -->
<robot name="props">
  <link name="base_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.018"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.05"/></geometry></collision>
  </link>
  <link name="rotor_1"><inertial><origin xyz="0.1 0.1 0.02"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="rotor_1_joint" type="fixed"><parent link="base_link"/><child link="rotor_1"/></joint>
  <link name="rotor_2"><inertial><origin xyz="-0.1 0.1 0.02"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="rotor_2_joint" type="fixed"><parent link="base_link"/><child link="rotor_2"/></joint>
  <link name="rotor_3"><inertial><origin xyz="-0.1 -0.1 0.02"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="rotor_3_joint" type="fixed"><parent link="base_link"/><child link="rotor_3"/></joint>
  <link name="rotor_4"><inertial><origin xyz="0.1 -0.1 0.02"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="rotor_4_joint" type="fixed"><parent link="base_link"/><child link="rotor_4"/></joint>
</robot>
