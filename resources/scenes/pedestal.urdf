<?xml version="1.0"?>
<!-- A 0.2 m square pedestal, 0.75 m high, for an arm beside the project's table (docs/scenes.md). -->
<robot name="pedestal">
  <link name="pedestal">
    <visual>
      <origin xyz="0.1 -0.15 0.375" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.75"/></geometry>
      <material name="grey"><color rgba="0.45 0.45 0.5 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.1 -0.15 0.375" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.75"/></geometry>
    </collision>
  </link>
</robot>
