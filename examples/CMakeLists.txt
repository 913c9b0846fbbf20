# Small programs that show the library's use, compiled with every build and run by CTest.
foreach(example embed_controller run_case)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE auvsim_core)
  target_compile_definitions(example_${example} PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(AUVSIM_BUILD_TESTS)
    add_test(NAME example.${example} COMMAND example_${example})
  endif()
endforeach()
