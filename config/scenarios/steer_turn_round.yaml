# Event-based steering on the kid robot (steering paper §7, issue 16 item 5): stand 2 s, walk at
# 0.1 m/s, at 4 s NAV_GOAL direction 180° (the robot turns round, eq. 49), at 20 s NAV_GOAL
# destination (-1.9, 0.4) m ahead of the turned robot (eq. 54-55). Needs the steering overlay over the closed loop on the
# plan; tests/integration/test_steering.cpp runs it. By hand:
#   tools/stride launch sim --set SCENARIO=$PWD/config/scenarios/steer_turn_round.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
# NAV_GOAL coordinates: the step planner's odometry frame (origin at the standing robot's CoM,
# x along its heading at start).
name: steer_turn_round
duration_s: 38
end_after_fall_s: 1.0
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 4.0, nav: {mode: direction, heading_rad: 3.14159265358979}}
  - {t: 20.0, nav: {mode: destination, target_x_m: -1.9, target_y_m: 0.4}}
