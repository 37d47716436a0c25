# cdr_benchmark --stop-after: RRT cannot solve track N = 6 in 0.2 s, so after 2 failures in a row the other 2
# runs are not run and are logged unsolved at the cap. Args: BIN (build/bin), SCENARIO, WORK (scratch directory).
# Empty values (runs that were not run) must keep their place in the list.
cmake_policy(SET CMP0007 NEW)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${BIN}/cdr_benchmark --scenario ${SCENARIO} --robots 6 --planners RRT --runs 4 --time 0.2
                        --stop-after 2 --seed 1 --out ${WORK}/stop.log --json
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cdr_benchmark failed (${rc}): ${out}")
endif()
if(NOT out MATCHES "\"solved_runs\":0,.*\"stopped_runs\":2")
  message(FATAL_ERROR "expected 0 solved and 2 stopped runs: ${out}")
endif()
# The skipped runs in the log: cell_stopped 1 and time at the cap. A run line holds one value per property,
# in the order of the property lines above it.
file(READ ${WORK}/stop.log log)
string(REPLACE ";" "," log "${log}")
string(REPLACE "\n" ";" lines "${log}")
set(properties "")
set(stopped 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^[a-z_ ]+ (BOOLEAN|REAL|INTEGER|ENUM)$")
    list(APPEND properties "${line}")
  elseif(line MATCHES ", $")
    string(REPLACE ", " ";" values "${line}")
    list(FIND properties "cell_stopped BOOLEAN" stop_at)
    list(FIND properties "time REAL" time_at)
    list(GET values ${stop_at} stop)
    list(GET values ${time_at} time)
    if(stop STREQUAL "1" AND time STREQUAL "0.2")
      math(EXPR stopped "${stopped} + 1")
    endif()
  endif()
endforeach()
if(NOT stopped EQUAL 2)
  message(FATAL_ERROR "expected 2 runs logged with cell_stopped 1 at the 0.2 s cap, found ${stopped}")
endif()
