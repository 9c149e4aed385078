add_executable(stride-scenario main.cpp)
target_link_libraries(stride-scenario PRIVATE stride_node)
