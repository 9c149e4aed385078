# After config/overlays/adult_walk.yaml: the classical baseline of the steering paper, PD computed
# torque on all joints (eq. 38, stride::hzd::ComputedTorqueController), same reference and rate.
walking_control:
  controller: classical
