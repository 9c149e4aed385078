# The gait: pose spaces (fused-angle paper §III-B), and more to come. Pure C++ + Eigen.
stride_add_library(NAME gait DEPS stride_common stride_model stride_math Eigen3::Eigen)
