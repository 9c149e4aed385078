# stride-fast: the fast lockstep runner (a process group hosted in one OS process over memq://).
add_library(stride_fast_runner STATIC hosted_group.cpp hostable_programs.cpp)
target_include_directories(stride_fast_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_fast_runner PUBLIC stride_launcher stride_proc_sim stride_proc_scenario
                                                stride_proc_servo_driver stride_proc_state_estimator
                                                stride_proc_step_planner
                                                stride_proc_walking_control)
add_executable(stride-fast main.cpp)
target_link_libraries(stride-fast PRIVATE stride_fast_runner)
target_compile_definitions(stride-fast PRIVATE STRIDE_FAST_SOURCE_DIR="${STRIDE_SOURCE_DIR}")
