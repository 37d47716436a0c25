<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ompl_cdr</name>
  <version>0.1.0</version>
  <description>
    Multi-robot motion planning for congested spaces in OMPL: CDR-RRT (Composite Dynamic Region-biased RRT)
    and DR-RRT, guided by workspace skeletons (2D medial axis, 3D mean-curvature) and MAPF (CBS, PBS) with
    corridor-capacity conflicts.
  </description>
  <maintainer email="ompl-cdr@example.org">ompl_cdr developers</maintainer>
  <license>BSD-3-Clause</license>
  <license>GPL-3.0-or-later</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>ompl</depend>
  <depend>fcl</depend>
  <depend>eigen</depend>
  <depend>boost</depend>
  <depend>cgal</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>

  <test_depend>gtest</test_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
