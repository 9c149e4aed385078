# Attitude estimation (nonlinear passive complementary filter, plain complementary filter baseline),
# the IMU calibrations of the fused-angle paper §IV, the IMU pipeline and the state estimator behind
# the state_estimator process, and the kinematic state (CoM, DCM, support foot, from the URDF
# model). Pure C++ + Eigen (+ urdfdom through stride_model; stride_common for the params and the
# calibration file's parsing).
stride_add_library(NAME estimation DEPS stride_common stride_robot stride_math stride_model Eigen3::Eigen)
