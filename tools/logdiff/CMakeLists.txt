# stride_logdiff: message-by-message comparison of two logs (matched by utime per channel), used
# by the determinism tests, and the stride-logdiff command.
add_library(stride_logdiff STATIC src/log_compare.cpp)
target_include_directories(stride_logdiff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_executable(stride-logdiff src/main.cpp)
target_link_libraries(stride-logdiff PRIVATE stride_logdiff stride_logexport)
