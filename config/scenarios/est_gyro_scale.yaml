# Gyro scale calibrations (issue 3): trunk held, injected scale at a low and a high temperature,
# two turns out (1/3 turn per move) and two back in equal time (bias cancels), 4 pi in total.
name: est_gyro_scale
duration_s: 34
events:
  - {t: 0.0, trunk_hold: {pos_m: [0, 0, 0.6], rpy_rad: [0, 0, 0]}}
  - {t: 0.0, imu_errors: {gyro_bias_rad_s: [0.02, -0.015, 0.01], gyro_scale: [1.03, 1.03, 1.03], temperature_c: 25}}
  - {t: 2.0, calibrate: {kind: gyro_scale_low, duration_s: 14, reference_angle_rad: 12.566370614359172}}
  - {t: 3.0, trunk_move: {rpy_rad: [0, 0, 2.0943951023931953], duration_s: 1.5}}
  - {t: 4.5, trunk_move: {rpy_rad: [0, 0, 4.1887902047863905], duration_s: 1.5}}
  - {t: 6.0, trunk_move: {rpy_rad: [0, 0, 6.283185307179586], duration_s: 1.5}}
  - {t: 7.5, trunk_move: {rpy_rad: [0, 0, 4.1887902047863905], duration_s: 1.5}}
  - {t: 9.0, trunk_move: {rpy_rad: [0, 0, 2.0943951023931953], duration_s: 1.5}}
  - {t: 10.5, trunk_move: {rpy_rad: [0, 0, 0], duration_s: 1.5}}
  - {t: 17.0, imu_errors: {gyro_bias_rad_s: [0.02, -0.015, 0.01], gyro_scale: [0.98, 0.98, 0.98], temperature_c: 45}}
  - {t: 18.0, calibrate: {kind: gyro_scale_high, duration_s: 14, reference_angle_rad: 12.566370614359172}}
  - {t: 19.0, trunk_move: {rpy_rad: [0, 0, 2.0943951023931953], duration_s: 1.5}}
  - {t: 20.5, trunk_move: {rpy_rad: [0, 0, 4.1887902047863905], duration_s: 1.5}}
  - {t: 22.0, trunk_move: {rpy_rad: [0, 0, 6.283185307179586], duration_s: 1.5}}
  - {t: 23.5, trunk_move: {rpy_rad: [0, 0, 4.1887902047863905], duration_s: 1.5}}
  - {t: 25.0, trunk_move: {rpy_rad: [0, 0, 2.0943951023931953], duration_s: 1.5}}
  - {t: 26.5, trunk_move: {rpy_rad: [0, 0, 0], duration_s: 1.5}}
