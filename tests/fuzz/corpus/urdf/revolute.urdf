<?xml version="1.0"?>
<robot name="two">
  <link name="base"/><link name="mid"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="mid"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="mid"/><child link="tip"/>
    <origin xyz="0.2 0 0" rpy="0 1.57 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="1" velocity="0.5"/></joint>
</robot>
