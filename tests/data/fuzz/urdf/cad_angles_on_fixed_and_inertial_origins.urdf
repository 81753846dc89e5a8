<?xml version="1.0"?>
<!-- General (CAD) angles on a joint origin, an inertial origin and a fixed joint, and a fixed
     joint at -pi/4: used to give "internal error: a number without exact text" or a ~300-digit
     rational the re-read rejected. -->
<robot name="cad_angles">
  <link name="base"><inertial><origin xyz="0 0 0.05" rpy="0.649 0.1 -0.2"/><mass value="2"/>
    <inertia ixx="0.01" iyy="0.012" izz="0.009" ixy="0.0001" ixz="-0.0002" iyz="0.0003"/></inertial></link>
  <joint name="q1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="3.1416 2.7629E-18 0.6"/><axis xyz="0 0 1"/><limit effort="1" velocity="1" lower="-1" upper="1"/></joint>
  <link name="l1"><inertial><origin xyz="0.01 0 0.1" rpy="0 0.5 0"/><mass value="1.2"/>
    <inertia ixx="0.004" iyy="0.005" izz="0.003" ixy="0" ixz="0.0001" iyz="0"/></inertial></link>
  <joint name="plate" type="fixed"><parent link="l1"/><child link="l1_plate"/><origin xyz="0 0.02 0.2" rpy="0.3 -0.65 1.1"/></joint>
  <link name="l1_plate"><inertial><origin xyz="0 0 0.01" rpy="0.2 0 0"/><mass value="0.3"/>
    <inertia ixx="0.001" iyy="0.001" izz="0.0015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="q2" type="prismatic"><parent link="l1_plate"/><child link="l2"/>
    <origin xyz="0 0 0.05" rpy="0 0 0.5"/><axis xyz="1 0 0"/><limit effort="1" velocity="1" lower="-0.1" upper="0.1"/></joint>
  <link name="l2"><inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hand_joint" type="fixed"><parent link="l2"/><child link="hand"/><origin xyz="0 0 0.1" rpy="0 0 -0.7853981633974483"/></joint>
  <link name="hand"><inertial><origin xyz="-0.01 0 0.03"/><mass value="0.73"/>
    <inertia ixx="0.001" iyy="0.0025" izz="0.0017" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
