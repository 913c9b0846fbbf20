# The libFuzzer harness for the file loaders (the asan preset, built alone by the `fuzz` build
# preset; docs/dependencies.md) and the check that every build rejects the inputs in
# regressions/ as bad input.

if(AUVSIM_BUILD_TESTS)
  add_test(NAME fuzz.regressions
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_regressions.sh $<TARGET_FILE:auvsim_cli>
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
  set_tests_properties(fuzz.regressions PROPERTIES TIMEOUT 60)
endif()

if(AUVSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUVSIM_FUZZ needs Clang (libFuzzer): configure with the asan preset")
  endif()
  # The library is instrumented by the preset's -fsanitize=fuzzer-no-link; this links libFuzzer.
  add_executable(auvsim_fuzz_loaders loaders_fuzzer.cpp)
  target_link_libraries(auvsim_fuzz_loaders PRIVATE auvsim::auvsim auvsim_campaign auvsim_warnings)
  target_compile_options(auvsim_fuzz_loaders PRIVATE -fsanitize=fuzzer)
  target_link_options(auvsim_fuzz_loaders PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(auvsim_fuzz_loaders PRIVATE
    AUVSIM_FUZZ_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
endif()
