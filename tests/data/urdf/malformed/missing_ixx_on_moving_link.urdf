<?xml version="1.0"?>
<!-- A one-joint arm whose moving (link1) link has a malformed inertial (missing ixx): exit 2 naming this file and
     the link's line, never a silently dropped mass. -->
<robot name="malformed">
  <link name="base"/>
  <joint name="q1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit effort="1" velocity="1" lower="-1" upper="1"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="weld" type="fixed">
    <parent link="link1"/>
    <child link="tool"/>
    <origin xyz="0 0 0.2" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="tool">
    <inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
