# stride_spy (channel statistics, no LCM) and the stride-spy live terminal spy.
add_library(stride_spy STATIC src/monitor.cpp)
target_include_directories(stride_spy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_spy PUBLIC stride_lcmschema)

add_executable(stride-spy src/main.cpp)
target_link_libraries(stride-spy PRIVATE stride_spy stride_netns PkgConfig::LCM)
