# stride-truth-csv: SIM_TRUTH orientations as fused angles (CSV) for tools/plot/stride-plot.sh.
add_executable(stride-truth-csv src/truth_csv.cpp)
target_link_libraries(stride-truth-csv PRIVATE stride_logexport stride_math stride_lcmtypes)
