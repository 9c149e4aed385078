# stride_logexport: .lcmlog reader/writer, per channel statistics, CSV export (library for tests
# and other tools) and the stride-logexport command.
add_library(stride_logexport STATIC src/lcmlog.cpp)
target_include_directories(stride_logexport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_logexport PUBLIC stride_lcmschema)

add_executable(stride-logexport src/main.cpp)
target_link_libraries(stride-logexport PRIVATE stride_logexport)
