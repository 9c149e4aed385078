if(TARGET stride_walking_control_config)
  stride_add_gtest(NAME test_walking_control_config
                   SOURCES test_feedback_config.cpp test_cpg_config.cpp
                   DEPS stride_walking_control_config)
endif()
stride_add_gtest(NAME test_joint_command SOURCES test_joint_command.cpp DEPS stride_gait)
