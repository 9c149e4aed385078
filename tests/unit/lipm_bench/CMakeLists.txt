stride_add_gtest(NAME test_lipm_bench SOURCES test_lipm_bench.cpp test_preview_mpc.cpp
                 DEPS stride_lipm_bench_core TIMEOUT 300)
add_dependencies(test_lipm_bench stride-lipm-bench)  # the CLI test runs the executable
