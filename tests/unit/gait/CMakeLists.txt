file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(_tests)
  stride_add_gtest(NAME test_gait SOURCES ${_tests} DEPS stride_gait stride_common)
endif()
