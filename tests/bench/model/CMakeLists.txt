stride_add_benchmark(NAME bench_model SOURCES bench_model.cpp DEPS stride_model)
target_compile_definitions(bench_model PRIVATE STRIDE_SOURCE_DIR="${STRIDE_SOURCE_DIR}")
