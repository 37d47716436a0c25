# cdr_plan --dump-scenario: planning the dumped (expanded) scenario gives the same plan file as planning
# the family file, for the same seed. Args: BIN (build/bin), SCENARIO, ROBOTS, WORK (scratch directory).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${BIN}/cdr_plan --scenario ${SCENARIO} --robots ${ROBOTS} --planner CDRRRT --time 20
                        --seed 3 --dump-scenario ${WORK}/expanded.yaml --out ${WORK}/family_plan.yaml
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cdr_plan on the family failed (${rc})")
endif()
execute_process(COMMAND ${BIN}/cdr_plan --scenario ${WORK}/expanded.yaml --planner CDRRRT --time 20 --seed 3
                        --out ${WORK}/expanded_plan.yaml RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cdr_plan on the dumped scenario failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/family_plan.yaml ${WORK}/expanded_plan.yaml
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the plans of the family and of its dump differ")
endif()
