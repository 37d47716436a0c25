cmake_minimum_required(VERSION 3.16)
project(ompl_cdr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_cdr REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_cdr::ompl_cdr ompl_cdr::skeleton ompl_cdr::mapf)
# The drop-in example (docs/dropin.md) exactly as a user would build it: plain OMPL code plus the
# installed package.
add_executable(dropin_example ${CMAKE_CURRENT_SOURCE_DIR}/../../demos/dropin_example.cpp)
target_link_libraries(dropin_example PRIVATE ompl_cdr::ompl_cdr)
