# Overlay over config/processes.yaml: the closed-loop gait, the direct fused angle feedback of
# the fused-angle paper §V (P, D, I, timing, virtual slope; tuned in
# tests/integration/test_feedback.cpp) on the open-loop CPG that processes.yaml calibrates.
# Used by `tools/stride demo`; on any group:
#   tools/stride launch sim --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml
walking_control:
  feedback:
    enabled: true
    virtual_slope:             # §V-E on the swing leg (S5: with it the kid walks on under more
      enabled: true            # of the long forward pushes, 6/12 vs 4/12 in S5PushTable)
