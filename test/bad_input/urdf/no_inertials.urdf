<?xml version="1.0"?>
<!-- No link has an <inertial>: the robot has no mass at all. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>
</robot>
