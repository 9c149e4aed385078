# stride_add_library(NAME name [DEPS ...]): a library from libs/<name>/src/*.cpp with public headers
# under libs/<name>/include (included as <stride/<name>/...>). Header-only when src/ is empty.
function(stride_add_library)
  cmake_parse_arguments(A "" "NAME" "DEPS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(_srcs)
    add_library(stride_${A_NAME} STATIC ${_srcs})
    target_include_directories(stride_${A_NAME} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(stride_${A_NAME} PUBLIC ${A_DEPS})
    set_target_properties(stride_${A_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(stride_${A_NAME} INTERFACE)
    target_include_directories(stride_${A_NAME} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(stride_${A_NAME} INTERFACE ${A_DEPS})
  endif()
endfunction()

# stride_add_gtest(NAME test_name SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s]): one GoogleTest
# executable; each TEST becomes its own ctest entry.
include(GoogleTest)
function(stride_add_gtest)
  cmake_parse_arguments(A "" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${A_NAME} PRIVATE STRIDE_SOURCE_DIR="${STRIDE_SOURCE_DIR}"
                                              STRIDE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 120)
  endif()
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  # Simulator-in-the-loop tests run one at a time: each drives a whole process group in lockstep,
  # and two of them sharing 2 cores with unit tests slows every group to a crawl.
  set(_serial FALSE)
  if("integration" IN_LIST A_LABELS)
    set(_serial TRUE)
  endif()
  gtest_discover_tests(${A_NAME} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${A_TIMEOUT} LABELS "${A_LABELS}" RUN_SERIAL ${_serial})
endfunction()

# stride_add_benchmark(NAME bench_name SOURCES ... DEPS ...): a Google Benchmark executable
# (run by `tools/stride bench`, never by ctest: no timing asserts in tests).
function(stride_add_benchmark)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()
