cmake_minimum_required(VERSION 3.16)
project(ompl_cdr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMPL_CDR_WITH_CGAL "Build the 3D mean-curvature skeleton (links CGAL, GPL-3)" ON)
option(BUILD_TESTING "Build the GoogleTest suite" ON)
option(OMPL_CDR_FUZZ "Build the libFuzzer targets of test/fuzz (clang only; scripts/fuzz.sh)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(OmplCdrDependencies)

# Warnings apply to this project's own targets only.
add_library(ompl_cdr_warnings INTERFACE)
target_compile_options(ompl_cdr_warnings INTERFACE -Wall -Wextra)
# Static libraries export their private link dependencies (as LINK_ONLY, so no flags leak to consumers).
install(TARGETS ompl_cdr_warnings EXPORT ompl_cdrTargets)

add_subdirectory(skeleton)
add_subdirectory(mapf)
add_subdirectory(ompl_cdr)
add_subdirectory(demos)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(test)
endif()
if(OMPL_CDR_FUZZ)
  add_subdirectory(test/fuzz)
endif()

# ---- install and package export --------------------------------------------------------------------
include(CMakePackageConfigHelpers)
set(OMPL_CDR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_cdr)
install(EXPORT ompl_cdrTargets NAMESPACE ompl_cdr:: DESTINATION ${OMPL_CDR_CMAKE_DIR})
configure_package_config_file(cmake/ompl_cdrConfig.cmake.in ${PROJECT_BINARY_DIR}/ompl_cdrConfig.cmake
                              INSTALL_DESTINATION ${OMPL_CDR_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_cdrConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_cdrConfig.cmake ${PROJECT_BINARY_DIR}/ompl_cdrConfigVersion.cmake
              cmake/OmplCdrDependencies.cmake DESTINATION ${OMPL_CDR_CMAKE_DIR})
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_cdr/scenarios)
