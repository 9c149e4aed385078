# The kid robot's walking pipeline (walking_control's cpg and halt): the fused angle feedback, the
# step plan follower, the CPG, the joint command filter and the feed-forward torques composed into
# one object. Its own library because libs/planning (the follower) and libs/gait are both below it.
stride_add_library(NAME walking DEPS stride_common stride_gait stride_planning stride_model
                   Eigen3::Eigen)
