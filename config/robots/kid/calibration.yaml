# IMU calibration of this robot, written by state_estimator (CALIB_CMD) and read at
# its start-up. Delete it to return to the nominal IMU model of robot.yaml.
gyro_scale:                # true rate = scale(T) * raw, saturated linear in T
  low_temperature_c: 25
  low_scale: 1
  high_temperature_c: 45
  high_scale: 1
imu_to_trunk_wxyz: [0.99997223144426095, 0.001014815759690855, -0.0073828510319179667, 0]   # v_trunk = q v_imu
gyro_bias_rad_s: [0.019202563944801007, -0.014998366791207505, 0.0098700844892164394]   # IMU frame, raw
gyro_bias_temperature_c: 35   # IMU temperature of the bias
info:
  last: "orientation offset: pitch -0.01477 rad, roll 0.00203 rad"
