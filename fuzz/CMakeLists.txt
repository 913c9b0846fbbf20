# The libFuzzer harness for the file loaders (the `fuzz` preset; docs/dependencies.md).

if(AUVSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUVSIM_FUZZ needs Clang (libFuzzer): configure with the fuzz preset")
  endif()
  # The library is instrumented by the preset's -fsanitize=fuzzer-no-link; this links libFuzzer.
  add_executable(auvsim_fuzz_loaders loaders_fuzzer.cpp)
  target_link_libraries(auvsim_fuzz_loaders PRIVATE auvsim::auvsim auvsim_warnings)
  target_compile_options(auvsim_fuzz_loaders PRIVATE -fsanitize=fuzzer)
  target_link_options(auvsim_fuzz_loaders PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(auvsim_fuzz_loaders PRIVATE
    AUVSIM_FUZZ_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
endif()
