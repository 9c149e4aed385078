# The servo driver as a library (hostable by the fast lockstep runner) and its executable.
add_library(stride_proc_servo_driver STATIC servo_driver.cpp)
target_include_directories(stride_proc_servo_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_proc_servo_driver PUBLIC stride_node stride_actuation)
add_executable(stride-servo-driver main.cpp)
target_link_libraries(stride-servo-driver PRIVATE stride_proc_servo_driver)
