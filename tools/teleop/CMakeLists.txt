# stride-teleop: WALK_CMD from the keyboard (terminal) or one-shot from the command line.
add_executable(stride-teleop main.cpp)
target_link_libraries(stride-teleop PRIVATE stride_node stride_lcmtypes PkgConfig::LCM)
