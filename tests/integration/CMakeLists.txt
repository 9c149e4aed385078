# Simulator-in-the-loop tests: every test binary runs inside its own private network namespace
# (tools/netns/stride-netns), so parallel tests never hear each other and nothing leaves loopback.
set(_netns ${STRIDE_SOURCE_DIR}/tools/netns/stride-netns)
# Counts every message on the live network (receiver of the replay test).
add_executable(stride-lcm-count lcm_count.cpp)
target_link_libraries(stride-lcm-count PRIVATE PkgConfig::LCM)

file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_t ${_tests})
  get_filename_component(_n ${_t} NAME_WE)
  # The fuzz test is also the sanitizer build's test (`tools/stride sanitize`: ctest -L sanitize).
  set(_labels integration)
  if(_n STREQUAL "test_fuzz")
    set(_labels "integration;sanitize")
  endif()
  stride_add_gtest(NAME integration_${_n} SOURCES ${_t} DEPS stride_lcmtypes stride_lcmtypes_checked stride_logdiff PkgConfig::LCM yaml-cpp Eigen3::Eigen
                   LABELS "${_labels}" TIMEOUT 600)
  set_target_properties(integration_${_n} PROPERTIES CROSSCOMPILING_EMULATOR ${_netns})
  # The group's programs must be built before the test runs.
  add_dependencies(integration_${_n} stride-sim stride-servo-driver stride-state-estimator
                   stride-step-planner stride-walking-control stride-scenario stride-launch stride-fuzz stride-lcm-count
                   stride-spy stride-teleop stride-push stride-nav stride-fast stride-logdiff
                   stride-truth-csv)
  if(TARGET stride_lcmtypes_jar)  # lcm-spy's types (test_live_tools)
    add_dependencies(integration_${_n} stride_lcmtypes_jar)
  endif()
endforeach()
# The fast runner's test also checks its exec-line splitting directly.
target_link_libraries(integration_test_fast_runner PRIVATE stride_fast_runner)
