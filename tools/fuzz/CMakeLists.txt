add_executable(stride-fuzz main.cpp)
target_link_libraries(stride-fuzz PRIVATE stride_lcmtypes PkgConfig::LCM)
