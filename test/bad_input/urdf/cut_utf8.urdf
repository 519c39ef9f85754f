<?xml version="1.0"?>
<!-- A download cut off inside the three-byte en dash of a link named "gimbal â€“ pitch". -->
<robot name="cut">
  <link name="base"><inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="gimbal â