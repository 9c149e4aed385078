# The state estimator as a library (hostable by the fast lockstep runner) and its executable.
add_library(stride_proc_state_estimator STATIC state_estimator.cpp est_state_encoding.cpp)
target_include_directories(stride_proc_state_estimator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_proc_state_estimator PUBLIC stride_node stride_estimation stride_model
                                                         stride_math)
add_executable(stride-state-estimator main.cpp)
target_link_libraries(stride-state-estimator PRIVATE stride_proc_state_estimator)
