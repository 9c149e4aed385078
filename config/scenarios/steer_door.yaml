# S11 (c) on the kid robot (steering paper §7.3.2, Fig. 24, the paper's door y = -0.5 m scaled to
# -0.3 m): walk at 0.1 m/s and pass the door line y = -0.3 m with k1 = 0.8 (eq. 53); the path
# converges to y = -0.3 m and the walking direction q0 (eq. 39) to 0.
# tests/integration/test_steering.cpp runs it. By hand:
#   tools/stride launch sim --fast --set SCENARIO=$PWD/config/scenarios/steer_door.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
name: steer_door
duration_s: 32
end_after_fall_s: 1.0
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 3.0, nav: {mode: door, door_y_m: -0.3, door_gain: 0.8}}
