stride_add_benchmark(NAME bench_sim SOURCES bench_sim.cpp
                     DEPS stride_sim stride_logexport stride_lcmtypes stride_lcmtypes_checked)
target_compile_definitions(bench_sim PRIVATE STRIDE_SOURCE_DIR="${STRIDE_SOURCE_DIR}")
# LCM 1.3.1's decoders read doubles through an int64_t pointer (see tools/bench/CMakeLists.txt).
target_compile_options(bench_sim PRIVATE -fno-strict-aliasing)
