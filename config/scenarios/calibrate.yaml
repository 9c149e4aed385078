# IMU calibration of the robot as it is (no injected errors): gyro bias at rest, then the
# orientation offset with the trunk held upright. The result goes to the robot's calibration
# file (config/robots/<robot>/calibration.yaml unless state_estimator.calibration_file says
# otherwise), which every later run reads at start-up:
#   tools/stride launch sim --set SCENARIO=$PWD/config/scenarios/calibrate.yaml
name: calibrate
duration_s: 15
events:
  - {t: 0.5, calibrate: {kind: gyro_bias, duration_s: 8}}
  - {t: 9.0, trunk_hold: {pos_m: [0, 0, 0.6], rpy_rad: [0, 0, 0]}}
  - {t: 10.0, calibrate: {kind: orientation_offset, duration_s: 4}}
