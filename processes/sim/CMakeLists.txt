add_executable(stride-sim main.cpp)
target_link_libraries(stride-sim PRIVATE stride_node stride_sim)
