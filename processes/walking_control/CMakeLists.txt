# walking_control.feedback.* parsing, a library of its own so that a unit test can check it.
add_library(stride_walking_control_config STATIC feedback_config.cpp)
target_include_directories(stride_walking_control_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_walking_control_config PUBLIC stride_common stride_gait)

add_executable(stride-walking-control main.cpp pd_gravity.cpp hzd_control.cpp)
target_link_libraries(stride-walking-control PRIVATE stride_node stride_gait stride_model stride_planning
                      stride_control stride_hzd stride_walking_control_config)
