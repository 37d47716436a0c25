# ompl_cdr_tools — what only the executables need: the command-line parser (Boost.Program_options) and the
# --json writer (nlohmann-json). Not part of the installed library.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/src/*.cpp)
add_library(ompl_cdr_tools STATIC ${TOOLS_SOURCES})
target_include_directories(ompl_cdr_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools/include)
target_link_libraries(ompl_cdr_tools PUBLIC nlohmann_json::nlohmann_json Boost::program_options
                                     PRIVATE ompl_cdr_warnings)

# One executable per demos/<name>.cpp, landing in build/bin/. Argument parsing and printing only.
file(GLOB DEMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${DEMO_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^mapf_")
    target_link_libraries(${name} PRIVATE ompl_cdr_mapf ompl_cdr_warnings)  # no OMPL, no geometry
  else()
    target_link_libraries(${name} PRIVATE ompl_cdr ompl_cdr_tools ompl_cdr_warnings)
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
