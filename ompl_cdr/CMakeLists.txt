# ompl_cdr::ompl_cdr — the OMPL side: scenarios, multi-robot spaces, collision checking, plans, planners.
# src/ mirrors the layers: scenario/ (loading, families, maps), problem/ (spaces, collision checking, objectives,
# bounds), plan/ (timed plans: validation, retiming, files, pictures), planners/, detail/ (shared internals).
file(GLOB_RECURSE OMPL_CDR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ompl_cdr ${OMPL_CDR_SOURCES})
add_library(ompl_cdr::ompl_cdr ALIAS ompl_cdr)
target_include_directories(ompl_cdr PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ompl_cdr PUBLIC ompl_cdr_skeleton ompl_cdr_mapf ompl::ompl fcl Eigen3::Eigen
                               PRIVATE yaml-cpp urdfdom::urdfdom_model PNG::PNG ompl_cdr_warnings)
if(OMPL_CDR_WITH_CGAL)
  target_link_libraries(ompl_cdr PUBLIC ompl_cdr_skeleton_cgal)
endif()
install(TARGETS ompl_cdr EXPORT ompl_cdrTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The HTML viewer's page (script and style) is a file of its own, embedded into the library at build time.
set(OMPL_CDR_VIEWER_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/viewer/plan_viewer.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OMPL_CDR_VIEWER_PAGE})
file(READ ${OMPL_CDR_VIEWER_PAGE} OMPL_CDR_VIEWER_HTML)
configure_file(viewer/PlanViewerTemplate.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/PlanViewerTemplate.h @ONLY)
target_include_directories(ompl_cdr PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
