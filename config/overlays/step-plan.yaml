# Overlay over config/processes.yaml (and config/overlays/closed-loop.yaml): the gait walks on
# step_planner's adapted steps (step-timing paper: DCM step location and timing adaptation,
# STEP_PLAN) instead of the CPG's fixed steps; with the closed loop the plan's timing replaces
# the fused angle timing feedback (walking_control.step_plan.supersedes_timing_feedback). Both:
#   tools/stride launch sim --set \
#     CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml
walking_control:
  step_plan:
    enabled: true
