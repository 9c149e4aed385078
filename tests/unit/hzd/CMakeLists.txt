file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
stride_add_gtest(NAME test_hzd SOURCES ${_tests} DEPS stride_hzd stride_robot)
