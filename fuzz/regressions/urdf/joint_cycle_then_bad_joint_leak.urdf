<?xml version="1.0"?>
<robot name="every_element">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><mesh filename="mesh.stl" scale="2 2 2"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <link name="l2"><collision><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><geometry><mesh filename="package://pkg/mesh.stl"/></geometry></collision></link>
  <link name="l3"/>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
    <dynamics damping="0.1" friction="0"/>
    <safety_controller soft_lower_limit="-1.9" soft_upper_limit="1.9" k_velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="continuous"><parent link="l3"/><child link="l3"/><axis xyz="1 0 0"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child lin="tip"/>
    <limit l‘ˆš="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1" multiplier="-0.5" offset="0.1"/></joint>
</robot>
