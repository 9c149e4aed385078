# stride-bench-report: system figures (RTF, compute fractions, jitter, latency) of a run's log,
# used by tools/bench/run-bench.sh.
add_executable(stride-bench-report src/bench_report.cpp)
target_link_libraries(stride-bench-report PRIVATE stride_logexport stride_lcmtypes stride_lcmtypes_checked stride_node)
# LCM 1.3.1 lcm_coretypes.h decodes doubles through an int64_t pointer (strict-aliasing UB): at -O2
# GCC then returns the value a message held before decode() (seen: sim_clock_t m{}; decode -> 0).
target_compile_options(stride-bench-report PRIVATE -fno-strict-aliasing)
