<?xml version="1.0"?>
<!-- Bad-input case: its vehicle file duplicate_key.yaml gives rotor 2 its spin twice -->
<robot name="all_cw">
  <link name="base_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.018"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.05"/></geometry></collision>
  </link>
  <link name="rotor_1"/>
  <joint name="rotor_1_joint" type="fixed"><parent link="base_link"/><child link="rotor_1"/><origin xyz="0.2 0 0.02"/></joint>
  <link name="rotor_2"/>
  <joint name="rotor_2_joint" type="fixed"><parent link="base_link"/><child link="rotor_2"/><origin xyz="0 0.2 0.02"/></joint>
  <link name="rotor_3"/>
  <joint name="rotor_3_joint" type="fixed"><parent link="base_link"/><child link="rotor_3"/><origin xyz="-0.2 0 0.02"/></joint>
  <link name="rotor_4"/>
  <joint name="rotor_4_joint" type="fixed"><parent link="base_link"/><child link="rotor_4"/><origin xyz="0 -0.2 0.02"/></joint>
</robot>
