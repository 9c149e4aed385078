# Attitude estimation (nonlinear passive complementary filter, plain complementary filter baseline)
# and the IMU calibrations of the fused-angle paper §IV. Pure C++ + Eigen.
stride_add_library(NAME estimation DEPS stride_math Eigen3::Eigen)
