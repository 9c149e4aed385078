# Tests of tools/plot (stride-plot.sh, stride-truth-csv), tools/bench (stride-bench-report) and
# tools/push (stride-push argument handling; nothing is published: --dry-run).
stride_add_gtest(NAME test_tools_plot SOURCES test_tools_plot.cpp
                 DEPS stride_logexport stride_lcmtypes TIMEOUT 180)
add_dependencies(test_tools_plot stride-logexport stride-truth-csv stride-bench-report stride-push)
target_compile_definitions(test_tools_plot PRIVATE
  STRIDE_TOOLS_BIN="$<TARGET_FILE_DIR:stride-truth-csv>")
# LCM 1.3.1 lcm_coretypes.h decodes doubles through an int64_t pointer (strict-aliasing UB): at -O2
# GCC then returns the value a message held before decode() (seen: sim_clock_t m{}; decode -> 0).
target_compile_options(test_tools_plot PRIVATE -fno-strict-aliasing)
