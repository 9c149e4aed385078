# stride-bench-report: system figures (RTF, compute fractions, jitter, latency) of a run's log,
# used by tools/bench/run-bench.sh.
add_executable(stride-bench-report src/bench_report.cpp)
target_link_libraries(stride-bench-report PRIVATE stride_logexport stride_lcmtypes)
