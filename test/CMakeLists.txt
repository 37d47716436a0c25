find_package(GTest REQUIRED)
include(GoogleTest)
set(OMPL_CDR_TEST_DEFINITIONS OMPL_CDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMPL_CDR_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" OMPL_CDR_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One test executable per folder: test_skeleton, test_mapf, test_ompl_cdr.
# Each links only the library it tests, so one part builds while another is broken.
set(test_skeleton_libs ompl_cdr_skeleton)
if(OMPL_CDR_WITH_CGAL)
  list(APPEND test_skeleton_libs ompl_cdr_skeleton_cgal)
endif()
set(test_mapf_libs ompl_cdr_mapf)
set(test_ompl_cdr_libs ompl_cdr PNG::PNG)  # PNG: the map tests write images
foreach(part skeleton mapf ompl_cdr)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  if(sources)
    add_executable(test_${part} ${sources})
    target_link_libraries(test_${part} PRIVATE GTest::gtest_main ${test_${part}_libs} ompl_cdr_warnings)
    target_compile_definitions(test_${part} PRIVATE ${OMPL_CDR_TEST_DEFINITIONS})
    gtest_discover_tests(test_${part} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# An outside project that does find_package(ompl_cdr) against an install tree of this build.
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 900)
