# The step planner as a library (hostable by the fast lockstep runner) and its executable.
add_library(stride_proc_step_planner STATIC step_planner.cpp)
target_include_directories(stride_proc_step_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_proc_step_planner PUBLIC stride_node stride_planning)
add_executable(stride-step-planner main.cpp)
target_link_libraries(stride-step-planner PRIVATE stride_proc_step_planner)
