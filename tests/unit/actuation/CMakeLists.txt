file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
stride_add_gtest(NAME test_actuation SOURCES ${_tests} DEPS stride_actuation stride_common)
