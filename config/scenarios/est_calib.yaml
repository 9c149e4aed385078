# Estimator acceptance (issue 3): realistic IMU errors, gyro bias calibration at rest, trunk held
# upright for the orientation offset calibration, then scripted tilts up to 0.4 rad.
name: est_calib
duration_s: 36
events:
  - {t: 0.0, imu_errors: {gyro_bias_rad_s: [0.02, -0.015, 0.01], gyro_scale: [1, 1, 1], temperature_c: 35}}
  - {t: 0.5, calibrate: {kind: gyro_bias, duration_s: 8}}
  - {t: 9.0, trunk_hold: {pos_m: [0, 0, 0.6], rpy_rad: [0, 0, 0]}}
  - {t: 10.0, calibrate: {kind: orientation_offset, duration_s: 4}}
  - {t: 15.0, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [0, 0.4, 0], duration_s: 1.5}}
  - {t: 17.5, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [0, -0.4, 0], duration_s: 2.0}}
  - {t: 20.5, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [0.4, 0, 0], duration_s: 1.5}}
  - {t: 23.0, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [-0.4, 0, 0], duration_s: 2.0}}
  - {t: 26.0, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [0.28, 0.28, 0], duration_s: 1.5}}
  - {t: 28.5, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [-0.28, -0.28, 0.5], duration_s: 2.0}}
  - {t: 31.5, trunk_move: {pos_m: [0, 0, 0.6], rpy_rad: [0, 0, 0], duration_s: 1.5}}
