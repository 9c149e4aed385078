# IMU calibration of this robot, written by state_estimator (CALIB_CMD) and read at
# its start-up. Delete it to return to the nominal IMU model of robot.yaml.
gyro_scale:                # true rate = scale(T) * raw, saturated linear in T
  low_temperature_c: 25
  low_scale: 1
  high_temperature_c: 45
  high_scale: 1
imu_to_trunk_wxyz: [0.99997223144426095, 0.001014815759690855, -0.0073828510319179667, 0]   # v_trunk = q v_imu
gyro_bias_rad_s: [0.0091975684113906608, -0.0080029004499237322, 0.0048768822845071001]   # IMU frame, raw
info:
  last: "orientation offset: pitch -0.01477 rad, roll 0.00203 rad"
