# Stride process configuration: one section per process. Rates are configuration, not constants.
# Every key is checked at start-up: an unknown or misspelt key stops the process with its path.

sim:
  # Every parameter, its default, range, unit and doc: processes::SimProcessParams
  # (processes/sim/sim_process.hpp: rates, lockstep barrier, ground contact and the soft ground of
  # the steering paper's §6.3); listed here only what differs. max_real_time_factor 1.0:
  # config/overlays/interactive.yaml; the soft ground: config/overlays/adult_*.yaml, scenarios.
  lockstep:
    participants: [servo_driver, state_estimator, step_planner, walking_control, scenario]
  contact:
    soft: {}

servo_driver:
  # Every parameter, its default, range, unit and doc: processes::ServoDriverParams
  # (processes/servo_driver/servo_driver.hpp) over actuation::CommandGuardParams (its `torque:`
  # limits) and actuation::ActuatorParams (`actuator:`); listed here only what differs.
  rate_hz: 1000
  safe_compliance: 0.8
  actuator:                      # the driver's estimate of the servo model, eq. (3); the simulator
                                 # has its own truth (config/robots/kid/robot.yaml servo:). Leg servos
                                 # (MX-106 class), the joints that carry the robot:
    a0_rad_per_nm_v: 5.1         # 1 / K, K = 0.196 N m / (rad V)
    a1_rad_s_per_rad_v: 8.2      # (viscous 0.15 + back-EMF 8.0 / 5.5 N m s/rad) / K
    a2_rad_v: 0.31               # Coulomb 0.06 N m / K
    a3_rad_v: 0.51               # static 0.10 N m / K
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
  # DCM step location + timing adaptation (step-timing paper) for the kid robot; STEP_PLAN is
  # valid while WALK_CMD.walk is set. Every parameter with its default (the kid robot's: Table I
  # scaled to the 0.9 m robot), range, unit and doc is declared once, in StepPlannerSettings
  # (processes/step_planner/step_planner_config.hpp) over planning::GaitStepPlannerParams
  # (libs/planning/include/stride/planning/gait_step_planner.hpp); list here only what differs.
  # Besides: support_switching (gait | timer), nominal.lateral_timing_bound (foot_separation |
  # paper_eq7). heading_from_estimator and steering.enabled: on in config/overlays/steering.yaml.
  # The sections, empty: where to override (the tests' writeConfig and STRIDE_TEST_SET need them).
  limit_cycle: {}
  step_model: {}
  deadband: {}
  lipm: {}
  nominal: {}
  adaptation: {}
  swing: {}
  steering: {}

walking_control:
  rate_hz: 200
  # The gait. controller: cpg (default; halt: the CPG standing; pd_gravity: torque robots,
  # config/overlays/adult.yaml). Defaults (list here only what differs): the CPG's in
  # gait::CpgParams (libs/gait/include/stride/gait/cpg.hpp), startup_blend_s and
  # acceleration_filter_s in gait::JointCommandParams, command_map (WALK_CMD m/s, rad/s = v_g *
  # these, calibrated in test_walking) in gait::MetricCommandMapParams, step_plan (walk on
  # STEP_PLAN; enabled in config/overlays/closed-loop.yaml and step-plan.yaml) in planning::StepPlanFollowerParams;
  # read in processes/walking_control/cpg_config.cpp. The sections, empty: where to override
  # (the tests' writeConfig and STRIDE_TEST_SET need them).
  cpg: {}
  command_map: {}
  step_plan: {}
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

scenario:
  rate_hz: 100                   # WALK_CMD rate and event time resolution
