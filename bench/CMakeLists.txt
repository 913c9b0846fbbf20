# Not part of `all`: the tests do not need them (scripts/test.sh --all and scripts/bench.sh build
# them by name, so CI still compiles them).
find_package(benchmark REQUIRED)
add_executable(auvsim_bench EXCLUDE_FROM_ALL simulation_bench.cpp trig_bench.cpp)
target_link_libraries(auvsim_bench PRIVATE auvsim_paper auvsim_warnings benchmark::benchmark_main)
target_compile_definitions(auvsim_bench PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(auvsim_convergence EXCLUDE_FROM_ALL convergence.cpp)
target_link_libraries(auvsim_convergence PRIVATE auvsim::auvsim auvsim_warnings)
target_compile_definitions(auvsim_convergence PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The sine and cosine's accuracy table (docs/performance.md): `auvsim_trig_accuracy [DRAWS]`.
add_executable(auvsim_trig_accuracy EXCLUDE_FROM_ALL trig_accuracy.cpp)
target_link_libraries(auvsim_trig_accuracy PRIVATE auvsim::auvsim auvsim_warnings)
