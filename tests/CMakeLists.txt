find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(auvsim_tests
  util_test.cpp
  decimal_text_test.cpp
  parameters_test.cpp
  plant_test.cpp
  vehicle_test.cpp
  current_test.cpp
  scenario_test.cpp
  simulation_test.cpp
  metrics_test.cpp
  reference_turning_test.cpp
  control/common_test.cpp
  control/lanes_test.cpp
  control/heading_test.cpp
  control/depth_test.cpp
  control/factory_test.cpp
  control/autopilot_test.cpp
  outputs_test.cpp
  messages_test.cpp
  analysis/manoeuvre_figures_test.cpp
  remus100_test.cpp
  manoeuvre_test.cpp
  six_dof_reduction_test.cpp
  lockstep_test.cpp
  guidance_test.cpp
  path_following_test.cpp
  plant_stepper_test.cpp
  trig_test.cpp
)
target_link_libraries(auvsim_tests PRIVATE auvsim::auvsim auvsim_warnings GTest::gtest_main Threads::Threads)
target_compile_definitions(auvsim_tests PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The lanes test passes 8-lane vectors between inline functions of its own file (no ABI crossing).
set_source_files_properties(control/lanes_test.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>")
# GoogleTest and the library's headers parsed once, not in each of the 17 files (CI time).
target_precompile_headers(auvsim_tests PRIVATE <gtest/gtest.h> <filesystem> <string> <vector>
  "${CMAKE_SOURCE_DIR}/include/auvsim/io/scenario_file.hpp"
  "${CMAKE_SOURCE_DIR}/include/auvsim/sim/simulate.hpp")
gtest_discover_tests(auvsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Campaigns (campaign/): draws, distributions, campaign files, the SQLite store; tuning.
add_executable(auvsim_campaign_tests campaign/campaign_test.cpp campaign/tuning_test.cpp)
target_link_libraries(auvsim_campaign_tests PRIVATE auvsim_campaign SQLite::SQLite3 auvsim_warnings
  GTest::gtest_main)
target_compile_definitions(auvsim_campaign_tests PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(auvsim_campaign_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The paper's claims on the 12-run reproduction: two processes (each runs the 12 runs once).
add_executable(auvsim_paper_tests claims_test.cpp)
target_link_libraries(auvsim_paper_tests PRIVATE auvsim_paper auvsim_warnings GTest::gtest_main)
target_compile_definitions(auvsim_paper_tests PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME paper.claims COMMAND auvsim_paper_tests --gtest_filter=ClaimsTest.*)
add_test(NAME paper.claims_characterisation
         COMMAND auvsim_paper_tests --gtest_filter=ClaimsCharacterisationTest.*)
set_tests_properties(paper.claims PROPERTIES LABELS paper TIMEOUT 300)
set_tests_properties(paper.claims_characterisation PROPERTIES LABELS "paper;characterisation"
                     TIMEOUT 300)

# Command-line and tool tests run the built binary.
foreach(name bad_input campaign determinism help_version interrupt manoeuvre no_partial tune
             output_destination
             meaningless_input run_outputs run_set store_integrity
             paths turn validate_shipped)
  add_test(NAME cli.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}.sh
           $<TARGET_FILE:auvsim_cli> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
endforeach()

# A campaign on 1 thread, 2 threads and 3 MPI ranks (auvsim-mpi; skipped without mpirun).
if(TARGET auvsim_cli_mpi)
  add_test(NAME cli.campaign_mpi
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_mpi.sh $<TARGET_FILE:auvsim_cli>
                   ${CMAKE_SOURCE_DIR} $<TARGET_FILE:auvsim_cli_mpi>)
  set_tests_properties(cli.campaign_mpi PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
endif()

# A controller family and a guidance law defined in the test's own files only
# (extension/toy_extension.cpp), linked into a copy of the command: a scenario file, --set and
# a campaign reach them with no edit of the library.
add_executable(auvsim_toy_cli extension/toy_extension.cpp ${CMAKE_SOURCE_DIR}/apps/auvsim/mpi_runner.cpp)
target_link_libraries(auvsim_toy_cli PRIVATE auvsim_cli_objects auvsim_warnings)
add_test(NAME cli.toy_extension
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extension/toy_extension_test.sh
                 $<TARGET_FILE:auvsim_toy_cli>)
set_tests_properties(cli.toy_extension PROPERTIES TIMEOUT 300)

# A run of 1e6 s with a sparse log under a memory cap (address-space limits and the sanitizers'
# shadow memory do not mix: skipped there).
add_test(NAME cli.long_sparse_log
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/long_sparse_log.sh $<TARGET_FILE:auvsim_cli>
                 ${CMAKE_SOURCE_DIR} $<BOOL:${AUVSIM_SANITIZE}>)
set_tests_properties(cli.long_sparse_log PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# The figure tool (Python, Debian's numpy/matplotlib): once on a synthetic fixture, once on a
# real results folder made by the binary (the fixture test below produces it first).
find_program(AUVSIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(AUVSIM_PYTHON3)
  add_test(NAME python.plot_fixture
           COMMAND ${AUVSIM_PYTHON3} -m unittest discover -s ${CMAKE_SOURCE_DIR}/tests/python)
  set(AUVSIM_REAL_RESULTS ${CMAKE_CURRENT_BINARY_DIR}/real_results)
  add_test(NAME python.make_real_results
           COMMAND $<TARGET_FILE:auvsim_cli> reproduce --out ${AUVSIM_REAL_RESULTS} --no-plots
                   --report ${AUVSIM_REAL_RESULTS}/reproduction.md
                   --scenarios ${CMAKE_SOURCE_DIR}/data/scenarios
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python.make_real_results PROPERTIES FIXTURES_SETUP real_results)
  add_test(NAME python.plot_real_results
           COMMAND ${AUVSIM_PYTHON3} -m unittest discover -s ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python.plot_real_results PROPERTIES FIXTURES_REQUIRED real_results
                       ENVIRONMENT "AUVSIM_RESULTS_DIR=${AUVSIM_REAL_RESULTS}")
  set_tests_properties(python.plot_fixture python.make_real_results python.plot_real_results
                       PROPERTIES LABELS python TIMEOUT 600)
endif()

# The Python bindings (python/, docs/python.md) with pytest, and the Python examples, against the
# module in this build tree.
if(TARGET auvsim_python)
  set(AUVSIM_PYTHON_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "MPLBACKEND=Agg"
      "AUVSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1"
      "AUVSIM_CLI=$<TARGET_FILE:auvsim_cli>")
  add_test(NAME python.bindings
           COMMAND ${AUVSIM_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider
                   ${CMAKE_SOURCE_DIR}/tests/python_bindings)
  set_tests_properties(python.bindings PROPERTIES ENVIRONMENT "${AUVSIM_PYTHON_ENV}"
                       LABELS python TIMEOUT 600)
  foreach(example compare_controllers path_following pd_heading small_campaign)
    add_test(NAME example.python.${example}
             COMMAND ${AUVSIM_PYTHON_INTERPRETER} ${CMAKE_SOURCE_DIR}/examples/python/${example}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example.python.${example} PROPERTIES ENVIRONMENT "${AUVSIM_PYTHON_ENV}"
                         LABELS python TIMEOUT 300)
  endforeach()
endif()

if(NOT AUVSIM_SANITIZE)
  add_executable(auvsim_alloc_tests alloc/no_allocation_test.cpp)
  target_link_libraries(auvsim_alloc_tests PRIVATE auvsim::auvsim auvsim_warnings GTest::gtest_main)
  target_compile_definitions(auvsim_alloc_tests PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(auvsim_alloc_tests DISCOVERY_TIMEOUT 60)
endif()

# The reproduction, bit for bit against the golden numbers made before the architecture step.
find_program(AUVSIM_GOLDEN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME golden.reproduction
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/golden/check.sh $<TARGET_FILE:auvsim_cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(golden.reproduction PROPERTIES TIMEOUT 600 LABELS golden)

# The installed package: examples built against it with find_package(auvsim).
if(NOT AUVSIM_SANITIZE)
  add_test(NAME install.find_package
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 600)
endif()
