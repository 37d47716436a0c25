# The tools on bad input (issue 11): every case must end by itself, quickly, with exit code 2 (or 1 when the
# time limit stopped it) and a message in the project's style; a signal or a timeout fails the case.
set(tool_case_script ${CMAKE_CURRENT_SOURCE_DIR}/ToolCase.cmake)
set(hardening_dir ${PROJECT_SOURCE_DIR}/test/data/hardening)

# tool_case(NAME TOOL EXIT MESSAGE ARGS a|b|c [SECONDS s] [INPUT file] [GENERATE file HEAD h LINE l REPEAT n TAIL t
#           SEPARATOR s]); EXIT may be a|b (either), MESSAGE "" (any stderr), SECONDS defaults to 30.
function(tool_case name tool exit message)
  cmake_parse_arguments(C "" "ARGS;SECONDS;INPUT;GENERATE;HEAD;LINE;REPEAT;TAIL;SEPARATOR" "" ${ARGN})
  if(NOT DEFINED C_SECONDS)
    set(C_SECONDS 30)
  endif()
  set(defs -DTOOL=$<TARGET_FILE:${tool}> "-DARGS=${C_ARGS}" "-DEXIT=${exit}" "-DMESSAGE=${message}"
           -DSECONDS=${C_SECONDS})
  foreach(var INPUT GENERATE HEAD LINE REPEAT TAIL SEPARATOR)
    if(DEFINED C_${var})
      list(APPEND defs "-D${var}=${C_${var}}")
    endif()
  endforeach()
  add_test(NAME tool_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${tool_case_script})
  set_tests_properties(tool_${name} PROPERTIES TIMEOUT 60)
endfunction()

# Every file of test/data/hardening through cdr_plan, with the text its header expects.
file(GLOB hardening_files CONFIGURE_DEPENDS ${hardening_dir}/*.yaml)
foreach(file ${hardening_files})
  get_filename_component(case ${file} NAME_WE)
  file(STRINGS ${file} expect REGEX "^# expect-text: ")
  string(REGEX REPLACE "^# expect-text: " "" expect "${expect}")
  string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" expect "${expect}")
  tool_case(plan_${case} cdr_plan 2 "cdr_plan: ${file}:.*${expect}" INPUT ${file}
            ARGS "--scenario|@INPUT@|--time|0.5")
endforeach()

# The issue's fuzz finds through the other two tools as well.
foreach(case inlet_box_1e308 warehouse_aisle_width_1e9 maze_radius_denormal maze_tunnel_width_4294967297
             warehouse_end_corridor_100000 hallway_speed_denormal_bay_rows)
  tool_case(skeleton_${case} cdr_skeleton 2 "cdr_skeleton: ${hardening_dir}/${case}.yaml:[0-9]+:[0-9]+: "
            INPUT ${hardening_dir}/${case}.yaml ARGS "--scenario|@INPUT@|--time|0.5")
  tool_case(benchmark_${case} cdr_benchmark 2 "cdr_benchmark: ${hardening_dir}/${case}.yaml:[0-9]+:[0-9]+: "
            INPUT ${hardening_dir}/${case}.yaml
            ARGS "--scenario|@INPUT@|--time|0.5|--runs|1|--out|${CMAKE_CURRENT_BINARY_DIR}/bad.log")
endforeach()
# RRT on the 1e308 box crashed as CDR-RRT did.
tool_case(plan_rrt_inlet_box_1e308 cdr_plan 2 "obstacles\\[0\\]\\.box\\.max\\[0\\]: must be at most 10000 m"
          INPUT ${hardening_dir}/inlet_box_1e308.yaml ARGS "--scenario|@INPUT@|--time|0.5|--planner|RRT")

# Inputs too large to keep in the tree, written by the case itself.
set(scratch ${CMAKE_CURRENT_BINARY_DIR})
tool_case(plan_repeated_keys_72MB cdr_plan 2 "the file has 72000000 bytes; the limit is 67108864 \\(64 MiB\\)"
          GENERATE ${scratch}/repeated_keys_72MB.yaml LINE "name: x" REPEAT 9000000 ARGS "--scenario|@INPUT@")
tool_case(plan_repeated_keys_10MB cdr_plan 2 ":2:1: name: duplicate key 'name' \\(first at line 1\\)"
          GENERATE ${scratch}/repeated_keys_10MB.yaml LINE "name: x" REPEAT 1250000 ARGS "--scenario|@INPUT@")
tool_case(skeleton_repeated_keys_10MB cdr_skeleton 2 ":2:1: name: duplicate key 'name'"
          GENERATE ${scratch}/repeated_keys_10MB_skeleton.yaml LINE "name: x" REPEAT 1250000
          ARGS "--scenario|@INPUT@")
# (Flow mappings: an unbalanced '[' would confuse CMake's lists.)
tool_case(plan_nested_100000 cdr_plan 2 "nested_100000.yaml:1:[0-9]+: [^ ]*a\\.a\\.a.*: nested more than 32 levels deep"
          GENERATE ${scratch}/nested_100000.yaml HEAD "description: " LINE "{a:" SEPARATOR " " REPEAT 100000
          ARGS "--scenario|@INPUT@")
tool_case(validate_nested_plan_100000 cdr_validate 2 "nested more than 32 levels deep"
          GENERATE ${scratch}/nested_plan.yaml HEAD "robots: " LINE "{a:" SEPARATOR " " REPEAT 100000
          ARGS "--scenario|${PROJECT_SOURCE_DIR}/scenarios/inlet.yaml|--plan|@INPUT@")
tool_case(validate_plan_error_style cdr_validate 2 "plan_style.yaml:3:[0-9]+: dimension: must be 2 or 3"
          GENERATE ${scratch}/plan_style.yaml HEAD "format: ompl_cdr_plan\\nversion: 1\\n" LINE "dimension: 4"
          REPEAT 1 TAIL "scenario: x\\nmakespan: 0\\nrobots: []\\n"
          ARGS "--scenario|${PROJECT_SOURCE_DIR}/scenarios/inlet.yaml|--plan|@INPUT@")

# scripts/fuzz.sh's timeout (yaml-cpp reports null nodes without end) through the plan reader too.
tool_case(validate_fuzz_yaml_cpp_endless_nulls cdr_validate 2 "malformed YAML: the parser reports more than"
          INPUT ${hardening_dir}/fuzz_yaml_cpp_endless_nulls.yaml
          ARGS "--scenario|${PROJECT_SOURCE_DIR}/scenarios/inlet.yaml|--plan|@INPUT@")

# An imported map is held to the same limits (here: robots of 10 um radius, --radius).
tool_case(plan_map_robot_too_small cdr_plan 2 "office.map: robot '[^']*': its size must be at least 0.001 m"
          ARGS "--map|${PROJECT_SOURCE_DIR}/scenarios/maps/office.map|--scen|${PROJECT_SOURCE_DIR}/scenarios/maps/office.scen|--agents|2|--radius|0.00001|--time|0.5")
# Imported maps too large to build geometry for: refused from the header (docs/scenarios.md, "Limits"); the
# merged-box limit is checked by MapImport.MapsBeyondTheLimitsAreRejectedBeforeTheirGeometryIsBuilt.
tool_case(plan_map_side_9000 cdr_plan 2 "side_9000.map:3: width: 9000 cells, more than the 8192 a map side may have"
          GENERATE ${scratch}/side_9000.map HEAD "type octile\\nheight 1\\nwidth 9000\\nmap\\n" LINE "." REPEAT 1
          ARGS "--map|@INPUT@|--scen|${scratch}/none.scen|--agents|1|--time|0.5")
tool_case(plan_map_cells_8M cdr_plan 2 "cells_8M.map:4: width x height: 2048 x 4096 = 8388608 cells, more than the 4194304"
          GENERATE ${scratch}/cells_8M.map HEAD "type octile\\nheight 4096\\nwidth 2048\\nmap\\n" LINE "." REPEAT 1
          ARGS "--map|@INPUT@|--scen|${scratch}/none.scen|--agents|1|--time|0.5")

# Long motions: stock OMPL planners ask their time limit between iterations only, and one RRTConnect connect
# loop over this 10 km hall checked motions for 44 s under --time 0.5 (Release) before the motion checks
# stopped at the limit (MultiRobotMotionValidator::setStopCondition). Now about 0.6 s; 10 s leaves room for
# the sanitizers and a loaded machine. cdr_benchmark: Benchmark's setup report and path checks as well.
set(long_hall ${PROJECT_SOURCE_DIR}/test/data/long_motions/long_hall.yaml)
foreach(planner RRT RRTConnect PRM DRRRT CDRRRT DecoupledPRM MRdRRT MAPFC CBSMP)
  tool_case(plan_long_hall_${planner} cdr_plan "0|1" "" INPUT ${long_hall} SECONDS 10
            ARGS "--scenario|@INPUT@|--time|0.5|--planner|${planner}")
endforeach()
tool_case(benchmark_long_hall cdr_benchmark 0 "" INPUT ${long_hall} SECONDS 10
          ARGS "--scenario|@INPUT@|--time|0.5|--runs|1|--planners|RRT,RRTConnect,MRdRRT|--out|${scratch}/long_hall.log")
# cdr_benchmark --simplify within each run's time limit: Benchmark's own simplification has none, and its
# collapseCloseVertices took 14.5 s on CDR-RRT's 653-state path after a --time 3 run here (three runs:
# 47.5 s). Now about 11 s in all (Release); the skeleton before the runs gets its own --setup-time, which
# the sanitizers on a busy machine need (it took 3.8 s there).
tool_case(benchmark_simplify_maze_cross_3d cdr_benchmark 0 "" SECONDS 35
          ARGS "--scenario|${PROJECT_SOURCE_DIR}/scenarios/maze_cross_3d.yaml|--robots|6|--planners|CDRRRT|--runs|3|--time|3|--setup-time|20|--simplify|--out|${scratch}/simplify.log")
# The skeleton shared by the runs: within one run's --time it cannot be built for short runs (the message
# says what to do); with --setup-time it can, and the runs go on with their own limit.
tool_case(benchmark_setup_within_run_time cdr_benchmark 1 "give building the planners more with --setup-time" SECONDS 10
          ARGS "--scenario|${PROJECT_SOURCE_DIR}/scenarios/maze_cross_3d.yaml|--robots|2|--planners|CDRRRT|--runs|1|--time|0.01|--out|${scratch}/setup_short.log")
tool_case(benchmark_setup_time cdr_benchmark 0 "" SECONDS 40
          ARGS "--scenario|${PROJECT_SOURCE_DIR}/scenarios/maze_cross_3d.yaml|--robots|2|--planners|CDRRRT|--runs|1|--time|0.05|--setup-time|30|--out|${scratch}/setup_long.log")

# scripts/synth_movingai.py: its maps and scens read by cdr_plan, their optimal lengths between cdr_plan's
# lower bound and mapf_solve's 4-connected paths (and the benchmark's own where ../shared has it), bad
# arguments exit 2 (test/tools/synth_movingai_test.py says what it checks).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME tool_synth_movingai
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/synth_movingai_test.py
                   --script ${PROJECT_SOURCE_DIR}/scripts/synth_movingai.py --bin ${PROJECT_BINARY_DIR}/bin
                   --work ${CMAKE_CURRENT_BINARY_DIR}/synth_movingai --benchmark ${PROJECT_SOURCE_DIR}/../shared/mapf-benchmark)
  set_tests_properties(tool_synth_movingai PROPERTIES TIMEOUT 120)
endif()
