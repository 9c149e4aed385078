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
    max_real_time_factor: 0.0    # > 0: simulated time at most this x the wall clock (1.0 in
                                 # config/overlays/interactive.yaml); 0: as fast as the group runs
  contact:                       # ground contact (Bullet multiplies ground and link coefficients;
    ground_friction: 1.0         # the links' are 1.0)
    restitution: 0.0
    ground_model: rigid          # rigid | soft at start-up; a scenario's ground event switches it
    soft:                        # compliant ground (steering paper §6.3), per contact point:
      stiffness_n_m: 4.0e4       # normal force = k * penetration + c * its rate
      damping_n_s_m: 800.0

servo_driver:
  rate_hz: 1000
  command_timeout_s: 0.1
  safe_compliance: 0.8
  max_step_rad: 0.35
  torque:                        # torque robots (robot.yaml servo.control_mode: torque): JOINT_CMD
    max_stiffness_nm_rad: 1.0e4  # joint PD gains beyond these are rejected ("range")
    max_damping_nm_s_rad: 1.0e3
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
  actuator_groups:               # joints whose servos differ from the above (keys not given: as above)
    - name: arm                  # MX-64 / MX-28 class
      joints: [left_shoulder_pitch, left_shoulder_roll, left_elbow_pitch, right_shoulder_pitch,
               right_shoulder_roll, right_elbow_pitch]
      a0_rad_per_nm_v: 13.6      # 1 / K, K = 0.0735 N m / (rad V)
      a1_rad_s_per_rad_v: 6.5    # (viscous 0.05 + back-EMF 3.0 / 7.0 N m s/rad) / K
      a2_rad_v: 0.27             # Coulomb 0.02 N m / K
      a3_rad_v: 0.54             # static 0.04 N m / K

state_estimator:
  # Every parameter, its default, range, unit and doc: estimation::StateEstimatorParams and
  # processes::StateEstimatorProcessParams (describe()); listed here only what differs from the
  # defaults (checked by StateEstimatorConfig.ProcessesYamlListsOnlyWhatDiffersFromTheDefaults).
  rate_hz: 500                   # EST_STATE; the attitude filter runs on every IMU sample
  calibration_file: ""           # "": <robot>/calibration.yaml (read at start-up, CALIB_CMD writes it)
  attitude:                      # nonlinear passive complementary filter (fused-angle paper [14])
    acc_trust_band_m_s2: 2.0     # accelerometer weight 1 - ||a| - g| / band: foot impacts ignored

step_planner:
  rate_hz: 200
  # DCM step location + timing adaptation (step-timing paper) for the kid robot. STEP_PLAN is
  # valid while WALK_CMD.walk is set; lengths m, times s.
  command_timeout_s: 0.5         # no WALK_CMD for this long: plan invalid (as walking_control)
  input_timeout_s: 0.1           # EST_STATE / GAIT_STATE older than this count as missing
  support_switching: gait        # gait: switch when GAIT_STATE's phase enters the other foot's
                                 # support (mu = 0 right, pi left); timer: at the planned touchdown.
                                 # Timer also while GAIT_STATE is stale or not walking.
  swing_samples: 10              # swing foot samples from now to touchdown in STEP_PLAN
  heading_from_estimator: false  # each step's frame from the trunk yaw at touchdown (EST_STATE),
                                 # the DCM turned by the yaw; false: the planned heading (the
                                 # straight-walking tests). On in config/overlays/steering.yaml
  steering:                      # NAV_GOAL -> per-step turn (steering paper §7, eq. 49-55)
    enabled: false               # needs heading_from_estimator; on in overlays/steering.yaml
    saturation_deg: 9.0          # Q_sat of eq. (51): the largest turn per step
    turn_gain: 1.0               # fraction of the saturated direction error turned per step
    arrival_radius_m: 0.15       # destination: reached within this, then no more turning
  limit_cycle:                   # plan on the DCM minus the gait's learned deviation from the LIPM
    enabled: true                # (DcmLimitCycle): undisturbed plan nominal, pushes answered
    bins: 20                     # over the nominal step duration, per stance foot
    learning_rate: 0.05          # per visit of a bin (about 20 steps of memory)
    warmup_visits: 20
    max_deviation_m: 0.2         # larger deviations (a push) are not learned
  lipm:
    com_height_m: 0.45           # z0: the kid's CoM height (paper 0.8 m), omega0 = 4.67 rad/s
    gravity_m_s2: 9.81
  nominal:                       # Table I (60 kg, 1.6 m class) scaled to the 0.9 m kid robot
    pelvis_width_m: 0.15         # l_p, nominal foot separation: hips are 0.11 m apart but the
                                 # 0.13 m wide feet (centre 12 mm outward) touch below 0.106 m
    step_length_min_m: -0.15     # L_min (paper -0.5; ~1/3 of the 0.44 m leg)
    step_length_max_m: 0.15      # L_max (paper 0.5)
    step_width_min_m: 0.11       # W_min: minimal foot separation, feet 4 mm apart (paper 0.1)
    step_width_max_m: 0.26       # W_max (paper 0.4, 2 l_p)
    step_duration_min_s: 0.3     # T_min (paper 0.2 s; servo bandwidth of the kid's legs)
    step_duration_max_s: 0.7     # T_max (paper 0.8 s ~ sqrt(0.45/0.8) scaled 0.6); with
                                 # [0.3, 0.7] stage 1 gives T_nom = 0.5 s (the CPG's 2 steps/s)
                                 # for forward walking up to L_max / 0.7 = 0.21 m/s
    lateral_timing_bound: foot_separation   # |v_y| T <= min(W_max - l_p, l_p - W_min) (or paper_eq7)
  adaptation:                    # stage 2 QP, eq. (14): weights on squared deviations from nominal
    timing_adaptation_enabled: true
    location_adaptation_enabled: true
    weight_step_x: 1.0           # alpha1 (1/m^2)
    weight_step_y: 1.0           # alpha2 (1/m^2)
    weight_tau: 5.0              # alpha3 (tau = exp(omega0 T) is dimensionless)
    weight_offset_x: 10000.0     # alpha4: "very high" on b (paper); S7 maxima settle from 1e4
    weight_offset_y: 10000.0     # alpha5
    min_time_to_touchdown_s: 0.005   # T >= t + one control period: never land in the past
    offset_tolerance_m: 0.001    # |b - b_nom| above this: nominal offset reported as not met
  swing:                         # swing foot trajectory, paper section III (eq. 15-17)
    enabled: true
    apex_height_m: 0.05          # Z_des at T/2 (the CPG's step_height 0.05)
    max_height_m: 0.08           # Z_max of eq. (17)
    height_samples: 16           # sampled 0 <= Z <= Z_max constraints
    weight_apex: 1.0
    weight_acceleration: 0.00001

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
    max_backward_m_s: 0.17
    max_sideways_m_s: 0.09
    max_turn_rad_s: 0.28
  feedback:
    enabled: false               # fused angle feedback (§V), tuned in tests/integration/test_feedback.cpp;
                                 # on in config/overlays/closed-loop.yaml (the demo)
    limit_cycle:                 # §V-A expected fused angles: offset + magnitude sin(mu + phase)
      roll_offset_rad: 0.0
      roll_magnitude_rad: 0.014  # measured walking on the spot, open loop (roll: +-0.014 at
      roll_phase_rad: 2.3        # the gait cycle, beside a slow +-0.03 sway)
      pitch_offset_rad: 0.0
      pitch_magnitude_rad: 0.0
      pitch_phase_rad: 0.0
      include_gait_lean: true    # the CPG's commanded forward / backward lean is expected
    proportional:                # mean filter, smooth deadband (eq. 11), gain -> e_P
      enabled: true
      mean_filter_s: 0.1
      deadband_lat_rad: 0.02
      deadband_sag_rad: 0.035
      gain_lat: 1.0
      gain_sag: 1.0
    derivative:                  # WLBF slope, smooth deadband, gain -> e_D
      enabled: true
      wlbf_window_s: 0.35
      deadband_lat_rad_s: 0.08
      deadband_sag_rad_s: 0.08
      gain_lat: 0.2
      gain_sag: 0.2
    integral:                    # EW integrator (eq. 12-14), mean filter, gain -> e_I
      enabled: true
      half_life_s: 5.0
      mean_filter_s: 0.0
      gain_lat: 1.0
      gain_sag: 1.0
      freeze_after_s: 0.1
      decay_after_s: 20.0
    actions:                     # K_a (eq. 9): nonzero entries by action and term of e (eq. 8)
      enabled: true
      gains:                     # §VI tuning (Feedback.TuningIdentifiesTheSagittalModel): LQR
                                 # g_P 0.038, g_D 0.142 s on d_theta (= p_sag 0.04, d_sag 0.7, as
                                 # e_D carries derivative.gain_sag 0.2), then by hand, as the
                                 # paper advises, more D and P: at the LQR gains the 1.5 cm step
                                 # down (S3) was marginal. The paper's arm angle (2.1 / 2.4)
                                 # barely moves the kid's pitch (light arms: 2 % fit) and
                                 # destabilised fast walking.
        hip_angle_sag: {p_sag: 0.2, d_sag: 1.4, i_sag: 0.2}   # I: a steady pitch error
      disabled: []               # e.g. [support_foot_angle_lat]
    support_fade:
      double_support_phase_rad: 0.6
      fade_phase_rad: 0.5
    timing:                      # eq. (15)-(17)
      enabled: true
      mean_filter_s: 0.1
      weight_factor: 1.4
      double_support_phase_rad: 0.6
      deadband_rad: 0.02
      gain_speed_up: 5.0
      gain_slow_down: 4.0        # paper's xs1 10.3 overshoots the kid: it rebounds and tips over
                                 # the other foot (S4, tests/integration/test_feedback.cpp)
      min_frequency_steps_s: 1.0   # never hold a step: tipped out over the edge of the support
      max_frequency_steps_s: 3.2   # foot, a frozen phase only keeps the swing foot in the air
    virtual_slope:               # §V-E (S5: Feedback.S5ContinuousPushVirtualSlopeOnOff, S5PushTable)
      enabled: false             # off here (the open-loop and single-mechanism runs); the
                                 # closed-loop overlay switches it on
      swing_leg_only: true       # lift the swinging foot only. The paper's form (false) also moves
                                 # the support legs, which on level ground tilts the trunk forward by
                                 # the virtual slope: a positive feedback on d_theta (see the header)
      min_angle_rad: 0.02        # d_theta oscillates +-0.07 walking forward: 0.04 left little
      gain_ascending_m_per_rad: 0.12   # geometric: the step length per unit v_g.x (2 x 0.4 m leg
      gain_descending_m_per_rad: 0.12  # x 0.15 rad), so the touchdown end rises by step x theta_v
    excitation:                  # §VI tuning (tools/tune): multisine added to one activation u_a
      enabled: false             # while walking steadily; GAIT_STATE.action_value logs u
      action: arm_angle_sag
      start_after_s: 2.0
      peak_amplitude: 0.15       # rad (m for com_shift_*)
      base_frequency_hz: 0.05    # period 20 s
      frequencies_hz: [0.15, 0.25, 0.4, 0.65, 0.85, 1.25, 1.6, 2.3, 2.7, 3.4, 4.3, 5.5]  # none on
                                 # the gait's 1 Hz cycle or its harmonics (in d anyway)
      ramp_in_s: 2.0
  step_plan:                     # walk on step_planner's adapted steps (STEP_PLAN, issue 6)
    enabled: false               # on in config/overlays/step-plan.yaml
    timing: true                 # planned touchdown time -> gait phase rate
    supersedes_timing_feedback: true   # while it does, feedback.timing (eq. 15-17) waits
    location: true               # planned landing - nominal landing -> step size offset
    turning: true                # planned yaw per step / T_nom -> the gait's turning (wz)
    max_step_offset: 0.6         # gait-command units per axis
    max_step_offset_rate_per_s: 4.0
    max_plan_age_s: 0.05
    min_frequency_steps_s: 1.0
    max_frequency_steps_s: 4.0
  cpg:
    frequency_steps_s: 2.0
    double_support_rad: 0.6
    step_height: 0.05
    step_height_grad_x: 0.02
    step_height_grad_y: 0.02
    foot_lift_trim_rad: 0.0
    hip_angle_extension_compensation: true   # lateral hip angle feedback keeps both feet down
    sag_swing_grad_fwd_rad: 0.15
    sag_swing_grad_bwd_rad: 0.12
    lat_swing_grad_rad: 0.065
    rot_swing_grad_rad: 0.10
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
    stop_blend_phase_rad: 6.28318   # two steps: a gentler halt after fast or turning walking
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
