# Actuator control scheme (fused-angle paper §III-A, eq. 1-3) and the servo driver's command guard.
stride_add_library(NAME actuation DEPS Eigen3::Eigen)
