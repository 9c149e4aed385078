# Overlay over config/processes.yaml + closed-loop.yaml + step-plan.yaml: event-based steering of
# the steering paper §7 on the kid robot. step_planner takes NAV_GOAL (direction, door,
# destination; from the scenario player or `tools/stride nav`), plans each step in the frame of the
# measured walking direction q0 = (q_l + q_r)/2 (eq. 39, the feet's mean yaw from EST_STATE;
# steering.q0_from_feet: false for the trunk yaw) and turns each step by the saturated direction
# error; walking_control turns the gait by the plan's per-step yaw. All three:
#   tools/stride launch sim --interactive --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
step_planner:
  heading_from_estimator: true
  steering:
    enabled: true
