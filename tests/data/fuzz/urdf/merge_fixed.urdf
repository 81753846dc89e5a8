<robot name="merge">
  <link name="base"><inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="q1" type="continuous"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/></joint>
  <link name="link1"><inertial><origin xyz="0.1 0 0"/><mass value="2"/><inertia ixx="0.01" iyy="0.015" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="weld" type="fixed"><parent link="link1"/><child link="payload"/><origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <link name="payload"><inertial><mass value="1"/><inertia ixx="0.004" iyy="0.008" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="q2" type="prismatic"><parent link="payload"/><child link="slider"/><axis xyz="1 0 0"/><limit effort="1" velocity="1" lower="0" upper="1"/></joint>
  <link name="slider"><inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
</robot>
