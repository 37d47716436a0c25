# ompl_cdr::mapf — MAPF on graphs with capacity conflicts (CBS, PBS). No OMPL, no geometry.
file(GLOB MAPF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ompl_cdr_mapf ${MAPF_SOURCES})
add_library(ompl_cdr::mapf ALIAS ompl_cdr_mapf)
set_target_properties(ompl_cdr_mapf PROPERTIES EXPORT_NAME mapf)
target_include_directories(ompl_cdr_mapf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_cdr_mapf PRIVATE ompl_cdr_warnings)
install(TARGETS ompl_cdr_mapf EXPORT ompl_cdrTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
