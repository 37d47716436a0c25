find_package(GTest REQUIRED)
include(GoogleTest)
set(OMPL_CDR_TEST_DEFINITIONS OMPL_CDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMPL_CDR_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" OMPL_CDR_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One test executable per folder: test_skeleton, test_mapf, test_ompl_cdr, test_alloc (tests that replace
# the global operator new, apart so that no other test runs with it).
# Each links only the library it tests, so one part builds while another is broken.
set(test_skeleton_libs ompl_cdr_skeleton)
if(OMPL_CDR_WITH_CGAL)
  list(APPEND test_skeleton_libs ompl_cdr_skeleton_cgal)
endif()
set(test_mapf_libs ompl_cdr_mapf)
set(test_alloc_libs ompl_cdr)
set(test_ompl_cdr_libs ompl_cdr ompl_cdr_tools PNG::PNG)  # PNG: the map tests write images
foreach(part skeleton mapf ompl_cdr alloc)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  if(sources)
    add_executable(test_${part} ${sources})
    target_link_libraries(test_${part} PRIVATE GTest::gtest_main ${test_${part}_libs} ompl_cdr_warnings)
    target_compile_definitions(test_${part} PRIVATE ${OMPL_CDR_TEST_DEFINITIONS})
    gtest_discover_tests(test_${part} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# An outside project that does find_package(ompl_cdr) against an install tree of this build, compiled and
# linked with this build's flags (a sanitizer build's static libraries need the sanitizer runtimes).
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 900)

# The HTML viewer in headless Chromium: robots drawn where the plan puts them at t = 0 and t = makespan/2
# (scripts/viewer_headless.py; exit 77 = skipped where Chromium is missing). The warehouse page's size is capped.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(case "inlet;0;0" "maze_cross_3d;4;0" "warehouse_1m;128;5000000")
    list(GET case 0 scenario)
    list(GET case 1 robots)
    list(GET case 2 max_bytes)
    # --time 120: planning warehouse_1m N=128 takes 2-3 s alone but was past 30 s once with the suite and
    # other builds sharing 2 cores; the planner stops when solved, so the limit only matters under load.
    set(args --bin ${PROJECT_BINARY_DIR}/bin --scenario ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.yaml
             --work ${PROJECT_BINARY_DIR}/test_viewer/${scenario} --time 120)
    if(robots)
      list(APPEND args --robots ${robots})
    endif()
    if(max_bytes)
      list(APPEND args --max-bytes ${max_bytes})
    endif()
    add_test(NAME viewer_headless_${scenario} COMMAND ${Python3_EXECUTABLE}
                  ${PROJECT_SOURCE_DIR}/scripts/viewer_headless.py check ${args})
    set_tests_properties(viewer_headless_${scenario} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
  endforeach()
endif()

# cdr_plan --dump-scenario end to end: the dumped scenario plans to the same plan file.
add_test(NAME cli_dump_scenario_roundtrip
         COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/bin -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/track.yaml
                 -DROBOTS=6 -DWORK=${PROJECT_BINARY_DIR}/dump-roundtrip
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/dump_scenario_roundtrip.cmake)
set_tests_properties(cli_dump_scenario_roundtrip PROPERTIES TIMEOUT 120)

# cdr_benchmark --stop-after: a planner's remaining runs are skipped after K failures in a row, logged at the cap.
add_test(NAME cli_benchmark_stop_after
         COMMAND ${CMAKE_COMMAND} -DBIN=${PROJECT_BINARY_DIR}/bin -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/track.yaml
                 -DWORK=${PROJECT_BINARY_DIR}/benchmark-stop-after -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/benchmark_stop_after.cmake)
set_tests_properties(cli_benchmark_stop_after PROPERTIES TIMEOUT 60)

add_subdirectory(tools)
