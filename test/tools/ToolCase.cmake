# One bad-input case for a tool (ctest -R tool_): runs TOOL with ARGS (a ;-list, @INPUT@ replaced by the
# input file) and checks that it ends by itself within SECONDS with exit code EXIT (not a signal; a|b: either)
# and that stderr matches the regular expression MESSAGE (empty: anything).
# With GENERATE, the input is first written to that file: HEAD, then LINE repeated REPEAT times (each
# followed by SEPARATOR, default a newline), then TAIL; this is how inputs too large to keep in the tree are
# made. ARGS are separated by '|'.
cmake_minimum_required(VERSION 3.16)
foreach(var TOOL ARGS EXIT MESSAGE SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "ToolCase.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT DEFINED SEPARATOR)
  set(SEPARATOR "\n")
endif()
if(DEFINED GENERATE)
  # HEAD and TAIL may write newlines as \n.
  string(REPLACE "\\n" "\n" HEAD "${HEAD}")
  string(REPLACE "\\n" "\n" TAIL "${TAIL}")
  string(REPEAT "${LINE}${SEPARATOR}" ${REPEAT} body)
  file(WRITE "${GENERATE}" "${HEAD}${body}${TAIL}")
  set(INPUT "${GENERATE}")
endif()
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "@INPUT@" "${INPUT}" args "${args}")
execute_process(COMMAND ${TOOL} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT ${SECONDS})
if(DEFINED GENERATE)
  file(REMOVE "${GENERATE}")
endif()
string(REPLACE "|" ";" exits "${EXIT}")
if(NOT "${code}" IN_LIST exits)
  message(FATAL_ERROR "expected exit code ${EXIT}, got '${code}' (a signal or timeout is not a number)\n"
                      "stderr: ${err}\nstdout: ${out}")
endif()
if(NOT "${MESSAGE}" STREQUAL "" AND NOT "${err}" MATCHES "${MESSAGE}")
  message(FATAL_ERROR "stderr does not match '${MESSAGE}':\n${err}")
endif()
message(STATUS "exit ${code}: ${err}")
