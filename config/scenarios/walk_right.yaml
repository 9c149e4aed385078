# Open-loop gait (issue 4): stand 2 s, walk sideways to the right at 0.05 m/s for 60 s, stop at a step boundary, stand 4 s.
# tests/integration/test_walking.cpp runs the same script with a shorter walking time
# (STRIDE_WALK_DURATION_S); run the full length with
#   build-gait/bin/stride-launch run config/groups/sim.yaml --out /tmp/walk_right \
#     --set SCENARIO=$PWD/config/scenarios/walk_right.yaml
name: walk_right
duration_s: 66
events:
  - {t: 2.0, walk: {vx_m_s: 0.0, vy_m_s: -0.05, wz_rad_s: 0.0}}
  - {t: 62.0, stop: {}}
