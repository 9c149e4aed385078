# S11 (d) on the kid robot (steering paper §7.4, Fig. 26, scaled to the kid's 0.1 m/s: the
# paper's (6, +-1) m become (1.5, +-0.5) m): walk to (1.5, 0.5) m, then to (1.5, -0.5) m.
# tests/integration/test_steering.cpp runs it. By hand:
#   tools/stride launch sim --fast --set SCENARIO=$PWD/config/scenarios/steer_destinations.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
name: steer_destinations
duration_s: 50
end_after_fall_s: 1.0
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 3.0, nav: {mode: destination, target_x_m: 1.5, target_y_m: 0.5}}
  - {t: 24.0, nav: {mode: destination, target_x_m: 1.5, target_y_m: -0.5}}
