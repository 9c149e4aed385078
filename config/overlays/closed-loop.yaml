# Overlay over config/processes.yaml: the shipped gait (issue 19 item 3), the closed loop on the
# step plan. The direct fused angle feedback of the fused-angle paper §V (P, D, I, virtual slope;
# tuned in tests/integration/test_feedback.cpp) on the open-loop CPG that processes.yaml
# calibrates, walking on step_planner's adapted steps (step-timing paper, STEP_PLAN: the plan's
# timing replaces the feedback's timing term, walking_control.step_plan.supersedes_timing_feedback).
# Used by `tools/stride demo`; on any group:
#   tools/stride launch sim --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml
# The closed loop without the plan: add a file setting walking_control.step_plan.enabled: false
# (Walking.DemoCourseOnThePlan compares the two).
walking_control:
  feedback:
    enabled: true
    virtual_slope:             # §V-E on the swing leg (S5: with it the kid walks on under more
      enabled: true            # of the long forward pushes, 6/12 vs 4/12 in S5PushTable)
  step_plan:
    enabled: true
step_planner:
  step_model:                  # lateral: the fitted gain only within 30 mm of residual, the
    absorption_limit_enabled: true  # LIPM's beyond (a push exceeds what the sole absorbs);
    max_absorbed_x_m: 1.0      # sagittal: no limit (15 mm there: demo x RMS 2.4 -> 24 mm, end
    max_absorbed_y_m: 0.03     # 0.35 m off). S8 left 2.75 N s at 6.25 s: fell without, walks on
  deadband:                    # the DCM residual through eq. (11) of the fused-angle paper
    enabled: true              # (planning::DcmDeadband): on the demo course (fast runner) the
    radius_x_m: 0.01           # step offsets off their limits 83.6 -> 97.6 % of the cycles, the
    radius_y_m: 0.03           # end 0.197 -> 0.163 m from the closed loop without the plan
                               # (with the lateral absorption limit above: 96.4 %, 0.054 m)
