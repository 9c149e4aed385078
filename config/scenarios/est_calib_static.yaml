# Static IMU calibrations only (gyro bias at rest, then orientation offset with the trunk held
# upright): the calibrated robot the standing-accuracy test starts from.
name: est_calib_static
duration_s: 15
events:
  - {t: 0.0, imu_errors: {gyro_bias_rad_s: [0.02, -0.015, 0.01], gyro_scale: [1, 1, 1], temperature_c: 35}}
  - {t: 0.5, calibrate: {kind: gyro_bias, duration_s: 8}}
  - {t: 9.0, trunk_hold: {pos_m: [0, 0, 0.6], rpy_rad: [0, 0, 0]}}
  - {t: 10.0, calibrate: {kind: orientation_offset, duration_s: 4}}
