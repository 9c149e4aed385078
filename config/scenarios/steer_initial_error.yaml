# S11 (a) on the kid robot (steering paper §7.3.1, Fig. 20-21): an initial yaw and lateral error,
# then C = 0 (eq. 49). Walk at 0.1 m/s turning at 0.3 rad/s for 2 s (the planner plans the turn,
# the gait follows it: ~30 deg off the x axis and a few cm to the left), then NAV_GOAL direction 0:
# the walking direction q0 (eq. 39) returns to the x axis. tests/integration/test_steering.cpp
# runs it. By hand:
#   tools/stride launch sim --fast --set SCENARIO=$PWD/config/scenarios/steer_initial_error.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
name: steer_initial_error
duration_s: 24
end_after_fall_s: 1.0
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.3}}
  - {t: 4.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 4.0, nav: {mode: direction, heading_rad: 0.0}}
