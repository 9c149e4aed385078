# The simulator as a library (hostable by the fast lockstep runner) and its executable.
add_library(stride_proc_sim STATIC sim_config.cpp sim_process.cpp sim_messages.cpp)
target_include_directories(stride_proc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_proc_sim PUBLIC stride_node stride_sim)
add_executable(stride-sim main.cpp)
target_link_libraries(stride-sim PRIVATE stride_proc_sim)
