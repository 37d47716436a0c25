<?xml version="1.0"?>
<robot name="broken">
  <link name="base_link">
    <collision>
      <geometry><cylinder radius="0.15" length="0.1"/></geometry>
