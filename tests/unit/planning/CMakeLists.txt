stride_add_gtest(NAME test_planning
  SOURCES test_lipm.cpp test_nominal_step.cpp test_step_adaptation.cpp test_swing_trajectory.cpp
          test_step_planner.cpp test_gait_coupling.cpp test_step_plan_follower.cpp
          test_dcm_limit_cycle.cpp test_steering.cpp test_support_odometry.cpp
          test_gait_step_planner.cpp test_dcm_deadband.cpp
  DEPS stride_planning)

# Allocation check of the per-cycle solves: malloc/calloc/realloc are wrapped at link time and
# operator new is replaced in the test, both counting while a flag is set.
stride_add_gtest(NAME test_planning_no_alloc SOURCES test_no_alloc.cpp DEPS stride_planning)
target_link_options(test_planning_no_alloc PRIVATE
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)

# step_planner's configuration (processes/step_planner/step_planner_config.*).
if(TARGET stride_proc_step_planner)
  stride_add_gtest(NAME test_step_planner_config SOURCES test_step_planner_config.cpp
                   DEPS stride_proc_step_planner)
endif()
