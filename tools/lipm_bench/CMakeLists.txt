# LIPM push-recovery bench of the step-timing paper (scenarios S6, S7). The simulation and
# scenarios are a small library so the tests can run them without the CLI.
find_package(CLI11 REQUIRED)
add_library(stride_lipm_bench_core STATIC src/simulation.cpp src/scenarios.cpp src/report.cpp)
target_include_directories(stride_lipm_bench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_lipm_bench_core PUBLIC stride_planning)
add_executable(stride-lipm-bench src/main.cpp)
target_link_libraries(stride-lipm-bench PRIVATE stride_lipm_bench_core CLI11::CLI11)
