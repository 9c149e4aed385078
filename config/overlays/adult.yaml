# Overlay over config/processes.yaml for the adult-size torque-controlled biped
# (config/robots/adult; config/groups/sim-adult.yaml applies it). The processes read the robot's
# control mode, torque limits and safe damping from its robot.yaml; here is what differs per
# process.
sim:
  lockstep:
    participants: [servo_driver, state_estimator, walking_control, scenario]

servo_driver:
  actuator_groups: []            # the kid's arm servos; torque drives take no eq. (3) parameters

walking_control:
  # PD + gravity compensation hold of the halt pose (stride::control::PdGravityHold) on EST_STATE;
  # JOINT_CMD MODE_TORQUE: gravity torques as feed-forward, the joint PD closed by servo_driver at
  # 1 kHz. The gravity part changes as slowly as the posture: 200 Hz is plenty.
  controller: pd_gravity
  pd_gravity:
    gravity_reference: feet_flat  # vertical of the feet (kinematics; the attitude estimate's lag
                                  # made it rock at ~1 Hz and fall: PdGravityHoldParams)
    est_timeout_s: 0.05          # older EST_STATE: no JOINT_CMD (servo_driver then damps)
    gains:                       # stiff enough to hold 41 kg on bent knees within ~1 cm; the
                                 # damping keeps the 1 kHz loop (one step of delay) well stable
      - {joints: [left_hip_yaw, right_hip_yaw], stiffness_nm_rad: 200.0, damping_nm_s_rad: 4.0}
      - joints: [left_hip_roll, left_hip_pitch, left_knee_pitch, right_hip_roll, right_hip_pitch,
                 right_knee_pitch]
        stiffness_nm_rad: 600.0
        damping_nm_s_rad: 12.0
      - joints: [left_ankle_pitch, left_ankle_roll, right_ankle_pitch, right_ankle_roll]
        stiffness_nm_rad: 300.0
        damping_nm_s_rad: 6.0
      - {joints: [left_ankle_yaw, right_ankle_yaw], stiffness_nm_rad: 50.0, damping_nm_s_rad: 0.5}
