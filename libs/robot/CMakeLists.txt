# robot.yaml, read once: the robot description the simulator and every process adapter share
# (joint order, drives, halt pose, foot and sole geometry). Pure C++, read from a common::Config.
stride_add_library(NAME robot DEPS stride_common stride_actuation)
