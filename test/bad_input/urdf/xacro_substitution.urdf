<?xml version="1.0"?>
<!-- A file called .urdf that still holds xacro: ${arm_length} in this comment does not count. -->
<robot name="quadrotor">
  <link name="base_link">
    <inertial><mass value="${body_mass}"/><inertia ixx="1.6e-5" iyy="1.7e-5" izz="2.9e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
