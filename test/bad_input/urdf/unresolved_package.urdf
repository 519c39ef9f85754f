<?xml version="1.0"?>
<!-- UR-style: a mass-0 base link whose collision mesh is named through a package that is nowhere
     to be found (the corpus test runs without ROS_PACKAGE_PATH or AMENT_PREFIX_PATH pointing at
     it). -->
<robot name="bad">
  <link name="base_link">
    <inertial><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="package://aerowrench_no_such_description/meshes/collision/base.stl"/></geometry></collision>
  </link>
  <link name="shoulder_link"><inertial><origin xyz="0 0 0.05"/><mass value="3.7"/><inertia ixx="0.01" iyy="0.01" izz="0.0066" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/><origin xyz="0 0 0.089"/>
    <axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="150" velocity="3.15"/>
  </joint>
</robot>
