# stride-nav: one NAV_GOAL (steering target: direction, door, destination, none).
add_executable(stride-nav src/main.cpp)
target_link_libraries(stride-nav PRIVATE stride_node stride_lcmtypes PkgConfig::LCM)
# LCM 1.3.1 lcm_coretypes.h strict-aliasing UB (see tools/push/CMakeLists.txt).
target_compile_options(stride-nav PRIVATE -fno-strict-aliasing)
