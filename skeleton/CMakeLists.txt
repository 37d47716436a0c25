# ompl_cdr::skeleton — workspace skeletons (2D medial axis). No OMPL. Boost licence deps only.
file(GLOB SKELETON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ompl_cdr_skeleton ${SKELETON_SOURCES})
add_library(ompl_cdr::skeleton ALIAS ompl_cdr_skeleton)
set_target_properties(ompl_cdr_skeleton PROPERTIES EXPORT_NAME skeleton)
target_include_directories(ompl_cdr_skeleton PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_cdr_skeleton PUBLIC Eigen3::Eigen Boost::boost PRIVATE ompl_cdr_warnings)
install(TARGETS ompl_cdr_skeleton EXPORT ompl_cdrTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# ompl_cdr::skeleton_cgal — the 3D mean-curvature-flow skeleton. Links CGAL packages that are GPL-3:
# anything linking this target is GPL-3. Kept to as few translation units as possible (slow to compile).
if(OMPL_CDR_WITH_CGAL)
  find_package(CGAL REQUIRED)
  file(GLOB SKELETON_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cgal/*.cpp)
  add_library(ompl_cdr_skeleton_cgal ${SKELETON_CGAL_SOURCES})
  add_library(ompl_cdr::skeleton_cgal ALIAS ompl_cdr_skeleton_cgal)
  set_target_properties(ompl_cdr_skeleton_cgal PROPERTIES EXPORT_NAME skeleton_cgal)
  target_link_libraries(ompl_cdr_skeleton_cgal PUBLIC ompl_cdr_skeleton PRIVATE CGAL::CGAL ompl_cdr_warnings)
  target_compile_definitions(ompl_cdr_skeleton_cgal PUBLIC OMPL_CDR_WITH_CGAL=1)
  # scripts/sanitize.sh: CGAL's templates take most of an hour to compile with ASan on two cores, so the
  # sanitizer run can build these two files uninstrumented (still linked and run by every 3D test).
  option(OMPL_CDR_CGAL_UNINSTRUMENTED "Compile the CGAL translation units without sanitizers" OFF)
  if(OMPL_CDR_CGAL_UNINSTRUMENTED)
    target_compile_options(ompl_cdr_skeleton_cgal PRIVATE -fno-sanitize=all -g0)
    # Eigen trusts malloc's alignment except under ASan, so its inline allocation functions differ between
    # instrumented and uninstrumented units; the linker keeps one copy of each, and a buffer realloc'ed by
    # one copy was freed by the other (ASan: bad-free in SimplicialLDLT). Both sides now take the ASan one;
    # without ASan (UBSan alone) both take the default one.
    if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
      target_compile_definitions(ompl_cdr_skeleton_cgal PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=0)
    endif()
  endif()
  install(TARGETS ompl_cdr_skeleton_cgal EXPORT ompl_cdrTargets)
endif()
