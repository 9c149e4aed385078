# Event-based steering on the kid robot (steering paper §7.3.2, Fig. 24): walk at 0.1 m/s and
# pass the door line y = -0.3 m with k1 = 0.8 (eq. 53); the path converges to y = -0.3 m and the
# walking direction to 0. For by-hand runs (not in the test suite):
#   tools/stride launch sim --set SCENARIO=$PWD/config/scenarios/steer_door.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml:$PWD/config/overlays/step-plan.yaml:$PWD/config/overlays/steering.yaml
# Measured (2026-12-18, SIM_TRUTH base): no fall; base y over [22, 32] s mean -0.263 m (min
# -0.366, max -0.172) for the line at -0.3 m; trunk yaw mean -10.2 deg, swinging about +-15 deg
# (the trunk yaw is q0 here, not the feet's mean direction: the gait's drift to the right, issue
# 19, shows as a yaw offset).
name: steer_door
duration_s: 32
end_after_fall_s: 1.0
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 3.0, nav: {mode: door, door_y_m: -0.3, door_gain: 0.8}}
