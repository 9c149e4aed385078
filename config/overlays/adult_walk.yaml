# Overlay over config/overlays/adult.yaml: the adult biped walks on the steering paper's proposed
# law (walking_control controller zmp, processes/walking_control/hzd_control.hpp), from a start in
# motion on its reference gait (sim.initial_state: config/overlays/adult_walk_start.yaml or
# adult_s9_start.yaml, made by stride-hzd-initial-state). adult_classical.yaml after this one
# selects the classical law (eq. 38) instead.
#   tools/stride launch sim-adult --set SCENARIO=$PWD/config/scenarios/adult_walk.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/adult_walk.yaml:$PWD/config/overlays/adult_walk_start.yaml
walking_control:
  # Torque control of an exact linearisation: 1 kHz, the servo bus's rate (hzd_control.hpp).
  rate_hz: 1000
  controller: zmp
  hzd:
    # The state predicted over the 3-tick pipeline latency (hzd/latency_predictor.hpp): with the
    # friction compensation's direction from the commanded motion (hzd/friction_compensation.hpp)
    # the swing sole lands 5-10x flatter and the q2 error at the section grows half as fast
    # (libs/hzd/README.md, "The swing foot lands rotating").
    latency: {enabled: true}
state_estimator:
  rate_hz: 1000                  # a fresh EST_STATE for every controller tick
