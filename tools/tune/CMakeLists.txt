# stride_tune: LQR-based tuning of the sagittal PD fused-angle feedback (fused-angle paper §VI):
# CSV reading, second-order model fit, Bryson weights from the data, LQR and PD gains; the
# stride-tune-fit command; and its unit test.
add_library(stride_tune STATIC src/csv.cpp src/tune.cpp)
target_include_directories(stride_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_tune PUBLIC stride_math Eigen3::Eigen)

add_executable(stride-tune-fit src/main_fit.cpp)
target_link_libraries(stride-tune-fit PRIVATE stride_tune)

stride_add_gtest(NAME test_tune SOURCES test/test_tune.cpp DEPS stride_tune)
