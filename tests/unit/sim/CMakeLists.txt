# Simulator core: URDF loading, servo and IMU models, the Bullet world (standing, pushes, terrain,
# trunk hold, determinism).
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(_tests)
  stride_add_gtest(NAME test_sim SOURCES ${_tests} DEPS stride_sim stride_control TIMEOUT 300)
endif()
