# Steering paper (Wang, Chevallereau, Rengifo): reference gait h^d(θ), ZMP / swing-ankle /
# partial-joint-angles controller, impact map, classical computed-torque baseline. Pure C++ + Eigen.
stride_add_library(NAME hzd DEPS stride_actuation stride_robot stride_model stride_math stride_planning Eigen3::Eigen)
