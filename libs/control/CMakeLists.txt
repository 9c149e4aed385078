# Joint-space torque control laws for torque-controlled robots (PD + gravity compensation hold).
stride_add_library(NAME control DEPS stride_model Eigen3::Eigen)
