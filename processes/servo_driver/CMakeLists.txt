add_executable(stride-servo-driver main.cpp)
target_link_libraries(stride-servo-driver PRIVATE stride_node stride_actuation)
