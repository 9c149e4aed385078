# Overlay over config/processes.yaml: the closed-loop gait, the direct fused angle feedback of
# the fused-angle paper §V (P, D, I, timing; tuned in tests/integration/test_feedback.cpp) on
# the open-loop CPG that processes.yaml calibrates. Used by `tools/stride demo`; on any group:
#   tools/stride launch sim --set CONFIG_OVERLAY=$PWD/config/overlays/closed-loop.yaml
walking_control:
  feedback:
    enabled: true
    virtual_slope:             # §V-E on the swing leg (S5: with it the kid walks on under long
      enabled: true            # forward pushes where it falls without; S5PushTable)
