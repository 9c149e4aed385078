# stride-push: one SIM_CONTROL command (push, terrain, reset, pause, resume).
add_executable(stride-push src/main.cpp)
target_link_libraries(stride-push PRIVATE stride_lcmtypes PkgConfig::LCM)
