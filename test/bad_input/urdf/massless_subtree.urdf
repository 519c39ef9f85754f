<?xml version="1.0"?>
<!-- A massless link on a prismatic joint whose only descendant, fixed to it, is massless too. -->
<robot name="bad">
  <link name="base"><inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="slider"/>
  <link name="marker"><inertial><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="slider"/>
    <axis xyz="1 0 0"/><limit lower="-0.1" upper="0.1" effort="5" velocity="1"/>
  </joint>
  <joint name="mark" type="fixed"><parent link="slider"/><child link="marker"/></joint>
</robot>
