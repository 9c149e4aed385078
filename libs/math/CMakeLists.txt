# Rotations and fused angles, filters, dense QP, LQR. Pure C++ + Eigen.
stride_add_library(NAME math DEPS Eigen3::Eigen)
