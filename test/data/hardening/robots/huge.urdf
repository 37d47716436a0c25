<?xml version="1.0"?>
<!-- A robot far beyond the size limit (tests only). -->
<robot name="huge">
  <link name="base">
    <collision><geometry><cylinder radius="100000" length="0.5"/></geometry></collision>
  </link>
</robot>
