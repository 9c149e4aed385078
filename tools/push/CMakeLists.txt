# stride-push: one SIM_CONTROL command (push, terrain, reset, pause, resume).
add_executable(stride-push src/main.cpp)
target_link_libraries(stride-push PRIVATE stride_node stride_lcmtypes PkgConfig::LCM)
# LCM 1.3.1 lcm_coretypes.h decodes doubles through an int64_t pointer (strict-aliasing UB): at -O2
# GCC then returns the value a message held before decode() (seen: sim_clock_t m{}; decode -> 0).
target_compile_options(stride-push PRIVATE -fno-strict-aliasing)
