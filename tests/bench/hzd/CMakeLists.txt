stride_add_benchmark(NAME bench_hzd SOURCES bench_hzd.cpp DEPS stride_hzd)
target_compile_definitions(bench_hzd PRIVATE STRIDE_SOURCE_DIR="${STRIDE_SOURCE_DIR}")
