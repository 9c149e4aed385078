# Step planner (issue 6): stand 2 s, walk forward at 0.1 m/s for 6 s, stop, stand 2 s.
# tests/integration/test_step_planner.cpp checks STEP_PLAN (validity, 200 Hz, bounds, stage-1
# nominal values) on this script; run it by hand with
#   build-plan/bin/stride-launch run config/groups/sim.yaml --out /tmp/planner_walk \
#     --set SCENARIO=$PWD/config/scenarios/planner_walk.yaml
name: planner_walk
duration_s: 10
events:
  - {t: 2.0, walk: {vx_m_s: 0.1, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 8.0, stop: {}}
