<?xml version="1.0"?>
<!-- A rectangular warehouse cart, 0.5 m long and 0.3 m wide: a robot whose footprint turns with its yaw. -->
<robot name="cart">
  <link name="base_link">
    <collision>
      <geometry><box size="0.5 0.3 0.4"/></geometry>
    </collision>
  </link>
</robot>
