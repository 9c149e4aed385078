# DCM step location + timing adaptation (step-timing paper), swing trajectories. Pure C++ + Eigen.
stride_add_library(NAME planning DEPS stride_common stride_math Eigen3::Eigen)
