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
  actuator:                      # estimates of the servo (eq. 3); the simulator has its own truth
    a0_rad_per_nm_v: 0.0
    a1_rad_s_per_rad_v: 0.0
    a2_rad_v: 0.0
    a3_rad_v: 0.0
    stribeck_velocity_rad_s: 0.1
    full_p_gain: 32.0
    min_p_gain: 2.0

state_estimator:
  rate_hz: 500

step_planner:
  rate_hz: 200

walking_control:
  rate_hz: 200

scenario:
  rate_hz: 100                   # WALK_CMD rate and event time resolution
