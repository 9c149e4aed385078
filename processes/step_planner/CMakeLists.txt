add_executable(stride-step-planner main.cpp)
target_link_libraries(stride-step-planner PRIVATE stride_node stride_planning)
