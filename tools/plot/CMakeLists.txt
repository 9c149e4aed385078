# stride-truth-csv: SIM_TRUTH orientations as fused angles, or the feet at each touchdown
# (--impacts), as CSV for tools/plot/stride-plot.sh.
add_executable(stride-truth-csv src/truth_csv.cpp)
target_link_libraries(stride-truth-csv PRIVATE stride_logexport stride_math stride_planning stride_lcmtypes stride_lcmtypes_checked)
# LCM 1.3.1 lcm_coretypes.h decodes doubles through an int64_t pointer (strict-aliasing UB): at -O2
# GCC then returns the value a message held before decode() (seen: sim_clock_t m{}; decode -> 0).
target_compile_options(stride-truth-csv PRIVATE -fno-strict-aliasing)
