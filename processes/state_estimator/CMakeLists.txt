add_executable(stride-state-estimator main.cpp)
target_link_libraries(stride-state-estimator PRIVATE stride_node stride_estimation stride_model stride_math)
