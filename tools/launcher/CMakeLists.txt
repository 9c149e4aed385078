# stride_launcher (group files, process trees, supervisor, control socket, network namespace)
# and the stride-launch command.
add_library(stride_netns STATIC src/netns.cpp)
target_include_directories(stride_netns PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(stride_launcher STATIC src/group_config.cpp src/proc_tree.cpp src/supervisor.cpp
                                   src/control.cpp src/run_record.cpp)
target_include_directories(stride_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_launcher PUBLIC yaml-cpp stride_lcmtypes stride_netns)

add_executable(stride-launch src/main.cpp)
target_link_libraries(stride-launch PRIVATE stride_launcher)
target_compile_definitions(stride-launch PRIVATE STRIDE_LAUNCH_SOURCE_DIR="${STRIDE_SOURCE_DIR}")
