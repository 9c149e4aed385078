# Estimator standing accuracy, bias convergence and replay (issue 3): gyro bias 0.02 rad/s class.
name: est_stand
duration_s: 12
events:
  - {t: 0.0, imu_errors: {gyro_bias_rad_s: [0.02, -0.015, 0.01], gyro_scale: [1, 1, 1], temperature_c: 35}}
