# Stride process configuration: one section per process. Rates are configuration, not constants.
# Every key is checked at start-up: an unknown or misspelt key stops the process with its path.

sim:
  physics_rate_hz: 1000          # Bullet fixed step
  sensor_rate_hz: 1000           # SERVO_STATE and IMU
  truth_rate_hz: 1000            # SIM_TRUTH
  lockstep:
    participants: [servo_driver, state_estimator, step_planner, walking_control, scenario]
    startup_timeout_s: 30        # wait this long for every participant's hello
    resend_after_s: 0.1          # re-send SIM_CLOCK if a participant has not answered
    drop_after_s: 2.0            # then stop waiting for it (reported)

servo_driver:
  rate_hz: 1000
  command_timeout_s: 0.1
  safe_compliance: 0.8
  max_step_rad: 0.35
  actuator:                      # the driver's estimate of the servo model, eq. (3); the simulator
                                 # has its own truth (config/robots/kid/robot.yaml servo:). Leg servos
                                 # (MX-106 class), the joints that carry the robot:
    a0_rad_per_nm_v: 5.1         # 1 / K, K = 0.196 N m / (rad V)
    a1_rad_s_per_rad_v: 8.2      # (viscous 0.15 + back-EMF 8.0 / 5.5 N m s/rad) / K
    a2_rad_v: 0.31               # Coulomb 0.06 N m / K
    a3_rad_v: 0.51               # static 0.10 N m / K
    stribeck_velocity_rad_s: 0.1
    full_p_gain: 32.0
    min_p_gain: 2.0

state_estimator:
  rate_hz: 500

step_planner:
  rate_hz: 200

walking_control:
  rate_hz: 200
  controller: cpg                # cpg: open-loop central pattern generator (fused-angle paper §III-C)
  use_feedforward: true          # actuator control scheme eq. (3) in servo_driver (false: raw positions)
  feedforward_torques: true      # single support model torques (§III-A) with the CPG's support coefficients
  startup_blend_s: 1.0           # robot.yaml halt pose -> the CPG halt pose
  command_timeout_s: 0.5         # no WALK_CMD for this long: stop at the next step boundary
  acceleration_filter_s: 0.02    # low-pass of the differentiated joint accelerations
  command_map:                   # WALK_CMD (m/s, rad/s) = v_g * these (calibrated, test_walking)
    max_forward_m_s: 0.20
    max_backward_m_s: 0.15
    max_sideways_m_s: 0.10
    max_turn_rad_s: 0.6
  feedback:
    enabled: false               # fused angle feedback (§V), issue 5
  cpg:
    frequency_steps_s: 2.0
    double_support_rad: 0.6
    step_height: 0.05
    step_height_grad_x: 0.02
    step_height_grad_y: 0.02
    foot_lift_trim_rad: 0.0
    sag_swing_grad_fwd_rad: 0.15
    sag_swing_grad_bwd_rad: 0.12
    lat_swing_grad_rad: 0.12
    rot_swing_grad_rad: 0.20
    sag_swing_phase_offset_rad: 0.0
    hip_swing_rad: 0.035
    hip_swing_grad_y_rad: 0.0
    hip_swing_phase_offset_rad: 0.0
    arm_swing_grad_rad: 0.2
    lean_grad_fwd_rad: 0.04
    lean_grad_bwd_rad: 0.01
    lean_acc_grad_x_rad_s: 0.1
    lean_acc_grad_y_rad_s: 0.0
    lean_acc_time_constant_s: 0.1
    start_blend_phase_rad: 3.14159
    stop_blend_phase_rad: 3.14159
    stopping_gcv_norm: 0.02
    halt_pose:                   # left limbs, abstract space (right mirrored)
      leg_extension: 0.0311
      leg_angle_x_rad: 0.03
      leg_angle_y_rad: 0.0
      leg_angle_z_rad: 0.0
      foot_angle_x_rad: 0.0
      foot_angle_y_rad: 0.0
      arm_extension: 0.0112
      arm_angle_x_rad: 0.1
      arm_angle_y_rad: -0.15
    compliance:                  # effort, fraction of full_p_gain
      leg: [0.65, 0.8, 0.8, 0.8, 1.0, 0.65]   # hip yaw, roll, pitch, knee, ankle pitch, roll
      arm: [0.2, 0.2, 0.2]
    command:                     # gait command limits (dimensionless v_g)
      max_norm: 1.0
      max_acc_x_per_s: 0.5
      max_acc_y_per_s: 0.5
      max_acc_z_per_s: 0.8
      max_jerk_per_s2: 2.0
      decel_to_accel_ratio: 1.0

scenario:
  rate_hz: 100                   # WALK_CMD rate and event time resolution
