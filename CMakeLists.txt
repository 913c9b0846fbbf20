cmake_minimum_required(VERSION 3.25)
project(auvsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AUVSIM_BUILD_TESTS "Build the tests" ON)
option(AUVSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(AUVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUVSIM_BUILD_EXAMPLES "Build the examples" ON)
option(AUVSIM_WERROR "Treat warnings as errors" ON)
option(AUVSIM_BUILD_PYTHON "Build the Python module (pybind11; docs/python.md)" OFF)
option(AUVSIM_FUZZ "Build the libFuzzer harness for the file loaders (Clang; the asan preset)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Build settings for the project's own targets (not exported: users choose their own flags).
add_library(auvsim_warnings INTERFACE)
target_compile_options(auvsim_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(AUVSIM_WERROR)
  target_compile_options(auvsim_warnings INTERFACE -Werror)
endif()
# IEEE arithmetic without fused multiply-add in every target of the project: auvsim's sine and
# cosine (core/sincos.hpp) and the lockstep lanes give one run's bits in every lane only so;
# the header refuses a build for a processor with FMA that lacks the definition.
target_compile_options(auvsim_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
target_compile_definitions(auvsim_warnings INTERFACE AUVSIM_FP_CONTRACT_OFF)
if(AUVSIM_SANITIZE)
  target_compile_options(auvsim_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(auvsim_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The library: one folder per part (docs/architecture.md).
add_library(auvsim
  src/core/frames.cpp
  src/core/lane_body.cpp
  src/core/sincos.cpp
  src/core/text.cpp
  src/core/parameter_block.cpp
  src/model/vehicle.cpp
  src/model/sprite200.cpp
  src/model/sprite200_lanes.cpp
  src/model/prestero6dof.cpp
  src/model/six_dof_model.cpp
  src/environment/current.cpp
  src/environment/current_lanes.cpp
  src/guidance/reference.cpp
  src/guidance/guidance.cpp
  src/guidance/schedule_guidance.cpp
  src/guidance/guidance_registry.cpp
  src/guidance/path.cpp
  src/guidance/path_following.cpp
  src/guidance/los_guidance.cpp
  src/guidance/ilos_guidance.cpp
  src/guidance/alos_guidance.cpp
  src/guidance/alos3d_guidance.cpp
  src/control/common.cpp
  src/control/bc.cpp
  src/control/smc.cpp
  src/control/bismc.cpp
  src/control/family_registry.cpp
  src/control/factory.cpp
  src/control/autopilot.cpp
  src/control/autopilot_lanes.cpp
  src/sim/scenario.cpp
  src/sim/plant.cpp
  src/sim/sensor_noise.cpp
  src/sim/simulator.cpp
  src/sim/trace_recorder.cpp
  src/sim/simulate.cpp
  src/sim/lockstep.cpp
  src/sim/lockstep_lanes.cpp
  src/sim/turning_test.cpp
  src/sim/scenario_parameters.cpp
  src/sim/manoeuvre.cpp
  src/sim/manoeuvre_report.cpp
  src/sim/six_dof_closed_loop.cpp
  src/analysis/metrics.cpp
  src/analysis/turning.cpp
  src/analysis/manoeuvre_figures.cpp
  src/analysis/straight_line_stability.cpp
  src/analysis/path_metrics.cpp
  src/io/toml_reader.cpp
  src/io/gain_tables.cpp
  src/io/vehicle_file.cpp
  src/io/six_dof_vehicle_file.cpp
  src/io/scenario_file.cpp
  src/io/path_reader.cpp
  src/io/profile_file.cpp
  src/io/file_kind.cpp
  src/io/json.cpp
  src/io/decimal_text.cpp
  src/io/outputs.cpp
)
add_library(auvsim::auvsim ALIAS auvsim)
set_target_properties(auvsim PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME auvsim)
target_include_directories(auvsim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(auvsim PUBLIC cxx_std_20)
# Position-independent code (a Python module links this static library) must not cost speed:
# without this, GCC may not inline a function into its callers in the same file, because with
# -fPIC it could be interposed at load time (measured: the plant derivative took 1.7 times as
# long, docs/performance.md).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(auvsim PRIVATE -fno-semantic-interposition)
endif()
target_link_libraries(auvsim
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE $<BUILD_INTERFACE:auvsim_warnings> tomlplusplus::tomlplusplus Eigen3::Eigen fmt::fmt)

# No fused multiply-add anywhere in the library: the lockstep lanes (built without it) must
# give the scalar plant's bits even where a user builds for a processor that has FMA. The
# x86-64 baseline has none, so this changes no result of the shipped build.
target_compile_options(auvsim PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# GCC zeroes and copies a structure of a few hundred bytes (a guidance output, a measurement of
# lanes) with `rep stos` / `rep movs`, whose start-up costs dozens of cycles on the AMD EPYC the
# benchmarks run on (measured: two thirds of the schedule guidance's tick). Up to 512 bytes it
# now writes them as an unrolled loop of moves; speed only, no value changes.
target_compile_options(auvsim PRIVATE
  $<$<CXX_COMPILER_ID:GNU>:-mmemset-strategy=unrolled_loop:512:noalign,libcall:-1:noalign>
  $<$<CXX_COMPILER_ID:GNU>:-mmemcpy-strategy=unrolled_loop:512:noalign,libcall:-1:noalign>)
# The lane bodies of the sine and cosine and the current, and the metrics' lanes, pass vectors between functions that
# are all inlined into one body per instruction set: the compilers' note that such a vector's ABI differs without
# AVX does not apply to them.
set_source_files_properties(src/core/sincos.cpp src/environment/current_lanes.cpp
  src/analysis/metrics.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>")
# The autopilot's lanes (src/control/autopilot_lanes.cpp) and the whole tick's
# (src/sim/lockstep_lanes.cpp) as those, and without errno for std::sqrt, so that the lanes'
# square roots vectorise (the argument is a sum of squares).
set_source_files_properties(src/control/autopilot_lanes.cpp src/sim/lockstep_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;$<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>")
# The lockstep lanes vectorise only without errno for std::sqrt (src/model/sprite200_lanes.cpp).
# Clang reports an `omp simd` loop it leaves scalar (at -O1, in the sanitizer builds) as a
# warning: the loops are still correct, only slower, so that report is not an error here.
set_source_files_properties(src/model/sprite200_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fopenmp-simd;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")

# The paper's reproduction: a user of the library's public API, in its own target.

add_library(auvsim_paper STATIC
  paper/src/study.cpp
  paper/src/paper_tables.cpp
  paper/src/claims.cpp
  paper/src/report.cpp
  paper/src/reproduce.cpp
  paper/src/calibration.cpp
)
target_include_directories(auvsim_paper PUBLIC paper/include)
target_link_libraries(auvsim_paper PUBLIC auvsim::auvsim PRIVATE auvsim_warnings fmt::fmt)

# Robustness campaigns (campaign/): many paired runs of a base scenario, stored in SQLite.
find_package(SQLite3 REQUIRED)
# NLopt (Debian's libnlopt-dev) for tuning: its derivative-free local and global algorithms
# (campaign/src/tuning.cpp, docs/dependencies.md).
find_package(NLopt CONFIG REQUIRED)
add_library(auvsim_campaign STATIC
  campaign/src/campaign.cpp
  campaign/src/campaign_file.cpp
  campaign/src/sqlite_support.cpp
  campaign/src/store.cpp
  campaign/src/report.cpp
  campaign/src/tuning.cpp
  campaign/src/tuning_file.cpp
  campaign/src/tuning_store.cpp
  campaign/src/tuning_report.cpp
)
add_library(auvsim::campaign ALIAS auvsim_campaign)
set_target_properties(auvsim_campaign PROPERTIES EXPORT_NAME campaign POSITION_INDEPENDENT_CODE ON)
target_include_directories(auvsim_campaign
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/campaign/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src/io)
target_link_libraries(auvsim_campaign PUBLIC auvsim::auvsim
  PRIVATE $<BUILD_INTERFACE:auvsim_warnings> SQLite::SQLite3 tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen
          NLopt::nlopt)
# The command's sources but the MPI runner, compiled once for `auvsim` and `auvsim-mpi`.
add_library(auvsim_cli_objects OBJECT
  apps/auvsim/main.cpp
  apps/auvsim/campaign.cpp
  apps/auvsim/tune.cpp
  apps/auvsim/command.cpp
  apps/auvsim/command_line.cpp
  apps/auvsim/run.cpp
  apps/auvsim/turn.cpp
  apps/auvsim/manoeuvre.cpp
  apps/auvsim/validate.cpp
  apps/auvsim/reproduce.cpp
  apps/auvsim/calibrate.cpp
  apps/auvsim/plot.cpp
)
target_link_libraries(auvsim_cli_objects PUBLIC auvsim_paper auvsim_campaign CLI11::CLI11 fmt::fmt
  PRIVATE auvsim_warnings)
target_compile_definitions(auvsim_cli_objects PRIVATE AUVSIM_VERSION="${PROJECT_VERSION}"
  AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(auvsim_cli apps/auvsim/mpi_runner.cpp)
set_target_properties(auvsim_cli PROPERTIES OUTPUT_NAME auvsim)
target_link_libraries(auvsim_cli PRIVATE auvsim_cli_objects auvsim_warnings)

# The same command built with MPI, `auvsim-mpi`, for campaigns under mpirun (OpenMPI from
# Debian, libopenmpi-dev; optional). A separate binary because linking MPI makes every process
# load six more shared libraries at start, which `auvsim run` and every short command would pay
# for nothing.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API, without the deprecated C++ bindings
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_executable(auvsim_cli_mpi apps/auvsim/mpi_runner.cpp)
  set_target_properties(auvsim_cli_mpi PROPERTIES OUTPUT_NAME auvsim-mpi)
  target_link_libraries(auvsim_cli_mpi PRIVATE auvsim_cli_objects auvsim_warnings MPI::MPI_CXX)
  target_compile_definitions(auvsim_cli_mpi PRIVATE AUVSIM_HAVE_MPI=1)
  install(TARGETS auvsim_cli_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  message(STATUS "auvsim: auvsim-mpi for campaigns under mpirun")
endif()

if(AUVSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Installation: the library, its headers, the command, and a package for find_package(auvsim).
install(TARGETS auvsim auvsim_campaign EXPORT auvsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/auvsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY campaign/include/auvsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS auvsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT auvsimTargets NAMESPACE auvsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvsim)
configure_package_config_file(cmake/auvsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/auvsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/auvsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/auvsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/auvsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvsim)

if(AUVSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUVSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(AUVSIM_BUILD_BENCHMARKS AND NOT AUVSIM_SANITIZE)
  add_subdirectory(bench)
endif()
# The fuzz harness (AUVSIM_FUZZ) and, with the tests, the check of its regression inputs.
add_subdirectory(fuzz)
