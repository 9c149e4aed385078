# Kid-size humanoid (igus Humanoid Open Platform class): the data every process shares.
# Read with yaml-cpp (stride::common::Config); the simulator's reader is stride::sim::loadRobotConfig
# (sim/include/stride/sim/robot_config.hpp). Units are in the key names; angles rad, lengths m.

robot:
  name: kid
  urdf: robot.urdf                  # relative to this file
  total_mass_kg: 6.43               # sum of the URDF link masses (tests check the URDF against it)
  trunk_mass_kg: 2.25               # trunk 1.85 + head 0.40 (the head is a fixed link on the trunk)
  height_m: 0.89                    # sole to top of head, zero pose
  leg_link_length_m: 0.20           # thigh = shank (hip pitch -> knee -> ankle)
  arm_link_length_m: 0.16           # upper arm = lower arm (shoulder -> elbow -> hand)
  hip_width_m: 0.11                 # between the two hip yaw axes
  sole_below_ankle_m: 0.039         # foot sole plane below the ankle point, foot frame
  foot_size_m: [0.21, 0.13, 0.02]   # foot box length, width, thickness
  foot_centre_offset_m: [0.01, 0.012, -0.029]  # box centre in the left foot frame (y mirrored right)
  trunk_link: trunk
  foot_links: [left_foot, right_foot]

# Joint order of every joint-indexed array in Stride (servo commands, joint states, poses).
joints: [left_hip_yaw, left_hip_roll, left_hip_pitch, left_knee_pitch, left_ankle_pitch,
         left_ankle_roll, right_hip_yaw, right_hip_roll, right_hip_pitch, right_knee_pitch,
         right_ankle_pitch, right_ankle_roll, left_shoulder_pitch, left_shoulder_roll,
         left_elbow_pitch, right_shoulder_pitch, right_shoulder_roll, right_elbow_pitch]

# Position-controlled servos, fused-angle paper eq. (1)-(2):
#   tau = clamp(K * V_B * p_gain * (q_d - q), +-tau_max(V_B)) - b_emf * qd - friction(qd)
#   friction(qd) = alpha_1 * qd + sgn(qd) * (alpha_2 * (1 - beta) + alpha_3 * beta),
#   beta = exp(-|qd| / v_s) (Stribeck)
# tau_max and the no-load speed scale with V_B / nominal_voltage_v; b_emf = tau_max / no-load
# speed (back-EMF of the driven motor, absent when the torque is off, so the velocity limit
# emerges from the torque-speed line).
servo:
  battery_voltage_v: 15.0           # V_B, 4S LiPo (the igus servo model's reference voltage)
  full_p_gain: 32.0                 # p_gain at effort 1.0 (Dynamixel P gain units)
  groups:
    leg:                            # MX-106 class
      joints: [left_hip_yaw, left_hip_roll, left_hip_pitch, left_knee_pitch, left_ankle_pitch,
               left_ankle_roll, right_hip_yaw, right_hip_roll, right_hip_pitch, right_knee_pitch,
               right_ankle_pitch, right_ankle_roll]
      torque_constant_nm_per_rad_v: 0.196  # K: 1 / alpha_0 of the igus servo model (0.17 * 2 * 15)
      max_torque_nm: 8.0            # stall torque at nominal voltage
      max_velocity_rad_s: 5.5       # no-load speed at nominal voltage
      nominal_voltage_v: 15.0
      viscous_friction_nm_s_rad: 0.15  # alpha_1 (gearbox; always present)
      coulomb_friction_nm: 0.06     # alpha_2
      static_friction_nm: 0.10      # alpha_3
      stribeck_velocity_rad_s: 0.1  # v_s in beta
      position_resolution_rad: 0.0015339808  # 12-bit encoder, 2 pi / 4096
      heating_c_per_nm2: 2.0        # steady-state winding temperature rise per (N m)^2
      thermal_time_constant_s: 300.0
    arm:                            # MX-64 / MX-28 class
      joints: [left_shoulder_pitch, left_shoulder_roll, left_elbow_pitch, right_shoulder_pitch,
               right_shoulder_roll, right_elbow_pitch]
      torque_constant_nm_per_rad_v: 0.0735  # K scaled with the stall torque (3 / 8 of the leg's)
      max_torque_nm: 3.0
      max_velocity_rad_s: 7.0
      nominal_voltage_v: 15.0
      viscous_friction_nm_s_rad: 0.05
      coulomb_friction_nm: 0.02
      static_friction_nm: 0.04
      stribeck_velocity_rad_s: 0.1
      position_resolution_rad: 0.0015339808
      heating_c_per_nm2: 6.0
      thermal_time_constant_s: 200.0
  ambient_temperature_c: 25.0

# Halt pose (also the simulator's initial pose): bent knees, hip and ankle pitch compensating so the feet are flat and the trunk is
# upright (ankle below hip), a slightly wide stance, arms down with the elbows a little bent.
# p_gains are full_p_gain times the igus halt efforts (arm 0.2, hip yaw 0.65, hip roll 0.8,
# hip pitch 0.8, knee 0.8, ankle pitch 1.0, ankle roll 0.65).
halt_pose:
  positions_rad:
    left_hip_yaw: 0.0
    left_hip_roll: 0.03
    left_hip_pitch: -0.25
    left_knee_pitch: 0.5
    left_ankle_pitch: -0.25
    left_ankle_roll: -0.03
    right_hip_yaw: 0.0
    right_hip_roll: -0.03
    right_hip_pitch: -0.25
    right_knee_pitch: 0.5
    right_ankle_pitch: -0.25
    right_ankle_roll: 0.03
    left_shoulder_pitch: 0.0
    left_shoulder_roll: 0.1
    left_elbow_pitch: -0.3
    right_shoulder_pitch: 0.0
    right_shoulder_roll: -0.1
    right_elbow_pitch: -0.3
  p_gains:
    left_hip_yaw: 20.8
    left_hip_roll: 25.6
    left_hip_pitch: 25.6
    left_knee_pitch: 25.6
    left_ankle_pitch: 32.0
    left_ankle_roll: 20.8
    right_hip_yaw: 20.8
    right_hip_roll: 25.6
    right_hip_pitch: 25.6
    right_knee_pitch: 25.6
    right_ankle_pitch: 32.0
    right_ankle_roll: 20.8
    left_shoulder_pitch: 6.4
    left_shoulder_roll: 6.4
    left_elbow_pitch: 6.4
    right_shoulder_pitch: 6.4
    right_shoulder_roll: 6.4
    right_elbow_pitch: 6.4

# IMU (nominal mounting; the simulator adds its own small misalignment error on top).
imu:
  link: imu                         # URDF link of the IMU board
  parent_link: trunk
  position_m: [-0.03, 0.0, 0.05]    # in the trunk frame (as in the URDF)
  rpy_rad: [0.0, 0.0, 0.0]          # IMU axes relative to the trunk axes
