<?xml version="1.0"?>
<!-- Seed: a tree (two arms on fixed mounts of the base, two prismatic fingers on arm A's wrist). -->
<robot name="tree_seed">
  <link name="base"><inertial><mass value="40"/><inertia ixx="2" iyy="2" izz="3" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="mount_a"/>
  <link name="mount_b"/>
  <joint name="fix_a" type="fixed"><parent link="base"/><child link="mount_a"/><origin xyz="0 0.3 0.2" rpy="0.3 0 0"/></joint>
  <joint name="fix_b" type="fixed"><parent link="base"/><child link="mount_b"/><origin xyz="0 -0.3 0.2" rpy="-0.3 0 1.5707963267948966"/></joint>
  <link name="a1"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.01" iyy="0.012" izz="0.011" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.01" iyy="0.012" izz="0.011" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b1"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.01" iyy="0.012" izz="0.011" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger_l"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.01" iyy="0.012" izz="0.011" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger_r"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.01" iyy="0.012" izz="0.011" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool_b"/>
  <joint name="qa1" type="revolute"><parent link="mount_a"/><child link="a1"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
  <joint name="qa2" type="continuous"><parent link="a1"/><child link="a2"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="qfl" type="prismatic"><parent link="a2"/><child link="finger_l"/><origin xyz="0.25 0 0"/><axis xyz="0 1 0"/><limit effort="1" velocity="1"/></joint>
  <joint name="qfr" type="prismatic"><parent link="a2"/><child link="finger_r"/><origin xyz="0.25 0 0"/><axis xyz="0 -1 0"/><limit effort="1" velocity="1"/></joint>
  <joint name="qb1" type="revolute"><parent link="mount_b"/><child link="b1"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
  <joint name="tool_b_joint" type="fixed"><parent link="b1"/><child link="tool_b"/><origin xyz="0.4 0 0"/></joint>
</robot>
