<?xml version="1.0"?>
<robot name="huge">
  <link name="base"><inertial><mass value="1e30"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><origin xyz="0 1e30 0" rpy="1e30 0 0"/><geometry><box size="1e30 1 1"/></geometry></collision></link>
  <link name="tip"><collision><geometry><mesh filename="mesh.stl" scale="1e30 1 1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="tip"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1" multiplier="1e30"/></joint>
</robot>
