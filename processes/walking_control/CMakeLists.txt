add_executable(stride-walking-control main.cpp)
target_link_libraries(stride-walking-control PRIVATE stride_node stride_gait stride_model stride_planning)
