if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_estimation.cpp)
  stride_add_benchmark(NAME bench_estimation SOURCES bench_estimation.cpp DEPS stride_estimation)
endif()
