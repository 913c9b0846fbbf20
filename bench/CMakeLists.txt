find_package(benchmark REQUIRED)
add_executable(auvsim_bench simulation_bench.cpp)
target_link_libraries(auvsim_bench PRIVATE auvsim_paper auvsim_warnings benchmark::benchmark_main)
target_compile_definitions(auvsim_bench PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(auvsim_convergence convergence.cpp)
target_link_libraries(auvsim_convergence PRIVATE auvsim::auvsim auvsim_warnings)
target_compile_definitions(auvsim_convergence PRIVATE AUVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
