# Finds ompl_cdr's dependencies and gives OMPL an imported target (Debian's OMPL config exports none).
# Shared by the build tree and by the installed ompl_cdrConfig.cmake.
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 REQUIRED)
find_dependency(Boost REQUIRED COMPONENTS graph program_options serialization filesystem system)
find_dependency(ompl REQUIRED)
find_dependency(fcl REQUIRED)
find_dependency(yaml-cpp REQUIRED)
find_dependency(urdfdom REQUIRED)
find_dependency(PNG REQUIRED)

if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
                                              INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
