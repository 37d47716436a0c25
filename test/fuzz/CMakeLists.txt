# libFuzzer targets (configure with -DOMPL_CDR_FUZZ=ON and clang; scripts/fuzz.sh does it in build-fuzz/).
# The libraries are built with -fsanitize=fuzzer-no-link (CMAKE_CXX_FLAGS), the targets link libFuzzer.
foreach(target scenario_loader plan_reader)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ompl_cdr ompl_cdr_warnings)
  target_compile_definitions(fuzz_${target} PRIVATE OMPL_CDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
