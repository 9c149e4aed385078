file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The process-level config check has its own executable (it links the servo driver's library).
list(FILTER _tests EXCLUDE REGEX "test_servo_driver_config\\.cpp$")
stride_add_gtest(NAME test_actuation SOURCES ${_tests} DEPS stride_actuation stride_common)
stride_add_gtest(NAME test_servo_driver_config SOURCES test_servo_driver_config.cpp
                 DEPS stride_proc_servo_driver)
