# Open-loop gait (issue 4): stand 2 s, turn on the spot counter-clockwise at 0.2 rad/s for 60 s, stop at a step boundary, stand 4 s.
# tests/integration/test_walking.cpp runs the same script with a shorter walking time
# (STRIDE_WALK_DURATION_S); run the full length with
#   build-gait/bin/stride-launch run config/groups/sim.yaml --out /tmp/walk_turn_left \
#     --set SCENARIO=$PWD/config/scenarios/walk_turn_left.yaml
name: walk_turn_left
duration_s: 66
events:
  - {t: 2.0, walk: {vx_m_s: 0.0, vy_m_s: 0.0, wz_rad_s: 0.2}}
  - {t: 62.0, stop: {}}
