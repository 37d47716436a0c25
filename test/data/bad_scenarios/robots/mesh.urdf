<?xml version="1.0"?>
<robot name="mesh_robot">
  <link name="base_link">
    <collision>
      <geometry><mesh filename="package://nowhere/base.stl"/></geometry>
    </collision>
  </link>
</robot>
