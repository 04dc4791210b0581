<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">î<parent link="a"/><child link="b"/><parent link="b"/></joint>
  <joint name="k" type="fixed"><parent link="b"/><child link="nowhere"/></joint>
</robot>
