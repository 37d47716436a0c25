<?xml version="1.0"?>
<!-- An iRobot Create-like base: the 0.15 m radius disc robot of the CDR-RRT paper. Only the root link's
     collision shape is used by ompl_cdr (a cylinder standing on its axis: a disc footprint in 2D). -->
<robot name="icreate">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.045"/>
      <geometry><cylinder radius="0.15" length="0.09"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.045"/>
      <geometry><cylinder radius="0.15" length="0.09"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.028"/>
    </inertial>
  </link>
  <link name="bumper"/>
  <joint name="bumper_joint" type="fixed">
    <parent link="base_link"/>
    <child link="bumper"/>
    <origin xyz="0.14 0 0.05"/>
  </joint>
</robot>
