# One executable per demos/<name>.cpp, landing in build/bin/. Argument parsing and printing only.
file(GLOB DEMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${DEMO_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^mapf_")
    target_link_libraries(${name} PRIVATE ompl_cdr_mapf ompl_cdr_warnings)  # no OMPL, no geometry
  else()
    target_link_libraries(${name} PRIVATE ompl_cdr ompl_cdr_warnings)
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
