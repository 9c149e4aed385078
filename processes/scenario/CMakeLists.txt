# The scenario player as a library (hostable by the fast lockstep runner) and its executable.
add_library(stride_proc_scenario STATIC scenario.cpp)
target_include_directories(stride_proc_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_proc_scenario PUBLIC stride_node stride_scenario)
add_executable(stride-scenario main.cpp)
target_link_libraries(stride-scenario PRIVATE stride_proc_scenario)
