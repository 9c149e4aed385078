# Overlay over config/processes.yaml: the gait walks on step_planner's adapted steps (step-timing
# paper: DCM step location and timing adaptation, STEP_PLAN) instead of the CPG's fixed steps.
# config/overlays/closed-loop.yaml (the shipped gait) already includes it; this file is for the
# open-loop gait on the plan, or with closed-loop.yaml where a list names both:
#   tools/stride launch sim --set CONFIG_OVERLAY=$PWD/config/overlays/step-plan.yaml
walking_control:
  step_plan:
    enabled: true
