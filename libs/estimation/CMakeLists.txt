# Attitude estimation (nonlinear passive complementary filter, plain complementary filter baseline),
# the IMU calibrations of the fused-angle paper §IV and the kinematic state (CoM, DCM, support foot,
# from the URDF model). Pure C++ + Eigen (+ urdfdom through stride_model).
stride_add_library(NAME estimation DEPS stride_math stride_model Eigen3::Eigen)
