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
    # The kid's gait shows a planned turn in its feet ~2 steps later (the gait command's jerk
    # limiter, the two-feet mean of eq. 39): steered on the measured q0 at Q_sat per step it
    # swings +-25 deg round the target (S11a, 6 s period); on q0 plus the last 2 planned turns
    # it settles (tests/integration/test_steering.cpp).
    lag_steps: 2
