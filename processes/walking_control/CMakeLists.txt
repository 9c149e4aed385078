# walking_control's configuration parsing (feedback, CPG), a library of its own so that a unit
# test can check it.
add_library(stride_walking_control_config STATIC feedback_config.cpp cpg_config.cpp)
target_include_directories(stride_walking_control_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_walking_control_config PUBLIC stride_common stride_walking)

# walking_control as a library (its controllers, hostable by the fast lockstep runner) and its
# executable.
add_library(stride_proc_walking_control STATIC walking_control.cpp cpg_control.cpp pd_gravity.cpp
            hzd_control.cpp)
target_include_directories(stride_proc_walking_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_proc_walking_control PUBLIC stride_node stride_walking stride_model
                      stride_control stride_hzd stride_walking_control_config)
add_executable(stride-walking-control main.cpp)
target_link_libraries(stride-walking-control PRIVATE stride_proc_walking_control)
