# S11 (b) on the kid robot (steering paper §7.3.1, Fig. 22-23): stand 2 s, walk at 0.1 m/s, at 4 s
# NAV_GOAL direction 180 deg (C = 180 deg, eq. 49): the robot turns round at up to Q_sat = 9 deg
# per step (~10 s) and walks along -x (q0 -> 180 deg). tests/integration/test_steering.cpp runs
# it. By hand:
#   tools/stride launch sim --fast --set SCENARIO=$PWD/config/scenarios/steer_turn_round.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
# NAV_GOAL coordinates: the step planner's odometry frame (origin at the standing robot's CoM,
# x along its heading at start).
name: steer_turn_round
duration_s: 24
end_after_fall_s: 1.0
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 4.0, nav: {mode: direction, heading_rad: 3.14159265358979}}
