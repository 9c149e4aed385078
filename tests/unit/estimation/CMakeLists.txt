file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The process-level config check has its own executable (it links the process library).
list(FILTER _tests EXCLUDE REGEX "test_state_estimator_config\\.cpp$")
if(_tests)
  stride_add_gtest(NAME test_estimation SOURCES ${_tests} DEPS stride_estimation stride_model)
endif()
stride_add_gtest(NAME test_state_estimator_config SOURCES test_state_estimator_config.cpp
                 DEPS stride_proc_state_estimator)
