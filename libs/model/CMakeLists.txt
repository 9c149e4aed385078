# URDF -> kinematic tree, forward kinematics, CoM, Jacobians, inverse dynamics, leg IK.
stride_add_library(NAME model DEPS Eigen3::Eigen PkgConfig::URDFDOM)
