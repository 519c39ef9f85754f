<?xml version="1.0"?>
<!-- Franka-style: a tool link with mass 0 (and a zero inertia) turned by a revolute joint, with
     nothing below it. -->
<robot name="bad">
  <link name="base"><inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool"><inertial><origin xyz="0 0 0.1"/><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tool_roll" type="revolute">
    <parent link="base"/><child link="tool"/>
    <axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="12" velocity="2.6"/>
  </joint>
</robot>
