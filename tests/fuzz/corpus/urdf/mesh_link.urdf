<?xml version="1.0"?>
<robot name="two">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base"><visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><mesh filename="box.stl" scale="0.5 0.5 0.5"/></geometry><material name="grey"/></visual>
    <collision><geometry><cylinder radius="0.02" length="0.1"/></geometry></collision>
    <inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"><visual><geometry><sphere radius="0.01"/></geometry></visual></link>
  <link name="slide"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="tip"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="tip"/><child link="slide"/><axis xyz="1 0 0"/><limit lower="0" upper="0.1" velocity="1" effort="1"/><mimic joint="j1" multiplier="0.1" offset="0"/></joint>
</robot>
