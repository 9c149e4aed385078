file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
stride_add_gtest(NAME test_robot SOURCES ${_tests} DEPS stride_robot)
