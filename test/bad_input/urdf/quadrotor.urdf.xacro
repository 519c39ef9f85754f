<?xml version="1.0"?>
<!-- Named *.xacro: refused by its name, though what it holds is plain URDF. -->
<robot name="quadrotor">
  <link name="base_link"><inertial><mass value="0.032"/><inertia ixx="1.6e-5" iyy="1.7e-5" izz="2.9e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
