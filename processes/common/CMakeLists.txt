# The runtime every process is built on: LCM node with input validation and reject counters,
# wall clock (absolute deadlines) and simulator clock (lockstep), fixed-rate loop, PROC_STATUS.
# This is the only place, with the process adapters, that knows LCM.
add_library(stride_node STATIC src/node.cpp src/channel_filter.cpp src/options.cpp src/robot_info.cpp src/group_clock.cpp src/process.cpp src/resource_usage.cpp src/tick_trigger.cpp)
target_include_directories(stride_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_node PUBLIC stride_common stride_actuation stride_robot PkgConfig::URDFDOM stride_lcmtypes stride_lcmtypes_checked PkgConfig::LCM Threads::Threads)
