<?xml version="1.0"?>
<!-- Saved as Latin-1 by an old editor: the degree sign below is the single byte 0xB0. -->
<robot name="latin1">
  <!-- arm mounted 90° down -->
  <link name="base"><inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
