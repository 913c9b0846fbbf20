find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB AUVSIM_TEST_SOURCES CONFIGURE_DEPENDS *_test.cpp control/*_test.cpp)
add_executable(auvsim_tests ${AUVSIM_TEST_SOURCES})
target_link_libraries(auvsim_tests PRIVATE auvsim_core GTest::gtest_main Threads::Threads)
target_compile_definitions(auvsim_tests PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(auvsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Command-line and tool tests run the built binary.
file(GLOB AUVSIM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${AUVSIM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:auvsim> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
endforeach()
