# Adult-size torque-controlled biped of the steering paper (Wang, Chevallereau, Rengifo, §2.1,
# Tables 1-2): 14 DOF, 3-DOF hips and ankles, 1-DOF knees, flat box feet whose four sole corners
# are the contact points. The data every process shares; read with yaml-cpp like the kid robot's
# (stride::sim::loadRobotConfig, stride::node::loadRobotInfo). Units in the key names; rad, m.
#
# How Table 1 was read (the paper's Fig. 1-2, which name the symbols, are missing from the text;
# the symbols are Khalil-Dombre frame distances of the chain foot 1 -> ... -> foot 2, so every
# pair (d4, d12), (d5, d11), ... is one segment of the stance and of the swing leg):
#   d4 = d12 = 0.392   shin: knee axis -> ankle point                  (given as shin length)
#   d5 = d11 = 0.392   thigh: hip point -> knee axis                   (given as thigh length)
#   d8 = 0.190         between the two hip points (hip width): the only distance between joint
#                      8 and joint 7, which are the two hips
#   l1 = l15 = 0.05925 ankle point above the sole: the foot-side offsets of joints 1 and 15
#   Lp = 0.207         foot (sole) length   ("p" for pied; Fig. 2 is the support foot with P1-P4)
#   lp = 0.08          foot (sole) width    (a narrow sole: the paper's classical law drives the
#                      ZMP to the lateral edge first, Fig. 9, consistent with a narrow foot)
#   d1 = d15 = 0.185   the least certain reading. With the foot given by Lp, lp, l1, no foot or leg
#                      dimension is left for it; the torso, whose size Table 1 otherwise lacks, is
#                      the one body it can size. Read as the torso CoM above the hip line.
# Not in the paper (own choices, plausible for a 41 kg biped, 1.24 m tall):
#   sole centre 0.02 m ahead of the ankle point (heel 0.0835 m behind, toe 0.1235 m ahead);
#   solid-box inertias: torso 0.20 x 0.30 x 0.40 m, thigh 0.10 x 0.10 x 0.392, shin 0.08 x 0.08 x
#   0.392 (segment CoM 0.17 m below the proximal joint, ~0.43 of the length as in humans), foot
#   0.207 x 0.08 x 0.02 (the collision box; its bottom face is the sole); the intermediate links of
#   the 3-DOF joints (hip yaw/roll 0.10 kg each, ankle pitch/roll 0.05 kg each) are taken out of
#   the thigh's and shin's Table 2 masses, so segment masses and the total stay the paper's.
#
# Paper joint numbering (support on leg 1, eq. 8 and 18-20) in this robot's joints, for stance
# leg S and swing leg W (S, W = left_ / right_): q1 S ankle_yaw, q2 S ankle_roll, q3 S ankle_pitch,
# q4 S knee_pitch, q5 S hip_pitch, q6 S hip_roll, q7 S hip_yaw, q8 W hip_yaw, q9 W hip_roll,
# q10 W hip_pitch, q11 W knee_pitch, q12 W ankle_pitch, q13 W ankle_roll, q14 W ankle_yaw.
# The paper's angles are relative rotations along the chain from the stance foot, so on the
# stance leg q_paper = -q_urdf (the URDF joints point from the trunk to the foot) and on the swing
# leg q_paper = +q_urdf. theta = q3 + q4/2 (eq. 8) = -(S ankle_pitch + S knee_pitch / 2): the pitch
# of the virtual stance leg (ankle point -> hip point) from the vertical of the stance foot,
# positive with the hip ahead of the ankle, exact for thigh = shin. state_estimator publishes it
# (EST_STATE.theta_rad; docs/architecture.md).

robot:
  name: adult
  urdf: robot.urdf                  # relative to this file
  total_mass_kg: 40.752             # torso 24.97 + 2 x (thigh 5.025 + shin 2.188 + foot 0.678)
  trunk_mass_kg: 24.97
  height_m: 1.243                   # sole to top of the torso box, zero pose
  leg_link_length_m: 0.392          # thigh = shin
  hip_width_m: 0.19                 # d8
  sole_below_ankle_m: 0.05925       # l1
  foot_size_m: [0.207, 0.08, 0.02]  # Lp, lp, collision box thickness
  foot_centre_offset_m: [0.02, 0.0, -0.04925]  # box centre in the foot frame (both feet)
  trunk_link: trunk
  foot_links: [left_foot, right_foot]

# Joint order of every joint-indexed array in Stride for this robot.
joints: [left_hip_yaw, left_hip_roll, left_hip_pitch, left_knee_pitch, left_ankle_pitch,
         left_ankle_roll, left_ankle_yaw, right_hip_yaw, right_hip_roll, right_hip_pitch,
         right_knee_pitch, right_ankle_pitch, right_ankle_roll, right_ankle_yaw]

# Torque-controlled actuators (current-controlled motor + gearbox, adult humanoid class). The
# simulator applies the commanded motor torque clamped to +-max_torque_nm (the URDF effort limits
# are the same numbers) plus the gearbox friction of eq. (2) of the fused-angle paper (viscous,
# Coulomb, static, implicit: it stops a joint, never reverses it). servo_driver clamps commands to
# the same limits and counts saturation. safe_damping_nm_s_rad is the drive's damping mode that
# servo_driver falls back to on a command timeout, NaN or e-stop: the robot sinks slowly instead
# of falling limp (applied by the drive, implicitly, so any value is numerically stable).
# torque_constant_nm_per_rad_v is the position-servo constant of eq. (1): 0, these are no
# position servos.
servo:
  control_mode: torque              # torque | position (the kid robot's servos; the default)
  battery_voltage_v: 48.0
  groups:
    hip_yaw:
      joints: [left_hip_yaw, right_hip_yaw]
      torque_constant_nm_per_rad_v: 0.0
      max_torque_nm: 60.0
      max_velocity_rad_s: 8.0
      nominal_voltage_v: 48.0
      viscous_friction_nm_s_rad: 0.1
      coulomb_friction_nm: 0.1
      static_friction_nm: 0.15
      position_resolution_rad: 9.5873799e-05  # 16-bit joint encoder, 2 pi / 65536
      safe_damping_nm_s_rad: 10.0
    hip_roll_pitch_knee:
      joints: [left_hip_roll, left_hip_pitch, left_knee_pitch, right_hip_roll, right_hip_pitch,
               right_knee_pitch]
      torque_constant_nm_per_rad_v: 0.0
      max_torque_nm: 150.0
      max_velocity_rad_s: 8.0
      nominal_voltage_v: 48.0
      viscous_friction_nm_s_rad: 0.2
      coulomb_friction_nm: 0.2
      static_friction_nm: 0.3
      position_resolution_rad: 9.5873799e-05
      safe_damping_nm_s_rad: 60.0
    ankle_pitch:
      joints: [left_ankle_pitch, right_ankle_pitch]
      torque_constant_nm_per_rad_v: 0.0
      max_torque_nm: 120.0
      max_velocity_rad_s: 8.0
      nominal_voltage_v: 48.0
      viscous_friction_nm_s_rad: 0.2
      coulomb_friction_nm: 0.2
      static_friction_nm: 0.3
      position_resolution_rad: 9.5873799e-05
      safe_damping_nm_s_rad: 30.0
    ankle_roll:
      joints: [left_ankle_roll, right_ankle_roll]
      torque_constant_nm_per_rad_v: 0.0
      max_torque_nm: 80.0
      max_velocity_rad_s: 8.0
      nominal_voltage_v: 48.0
      viscous_friction_nm_s_rad: 0.1
      coulomb_friction_nm: 0.1
      static_friction_nm: 0.15
      position_resolution_rad: 9.5873799e-05
      safe_damping_nm_s_rad: 20.0
    ankle_yaw:
      joints: [left_ankle_yaw, right_ankle_yaw]
      torque_constant_nm_per_rad_v: 0.0
      max_torque_nm: 40.0
      max_velocity_rad_s: 8.0
      nominal_voltage_v: 48.0
      viscous_friction_nm_s_rad: 0.05
      coulomb_friction_nm: 0.05
      static_friction_nm: 0.1
      position_resolution_rad: 9.5873799e-05
      safe_damping_nm_s_rad: 5.0
  ambient_temperature_c: 25.0

# Halt pose (also the simulator's initial pose): knees bent 0.4 rad, hip and ankle pitch -0.2 so
# that the trunk is upright and the virtual stance legs vertical (theta = 0), feet flat and below
# the hip points. p_gains: position-servo gains of eq. (1); 0 for torque actuators.
halt_pose:
  positions_rad:
    left_hip_yaw: 0.0
    left_hip_roll: 0.0
    left_hip_pitch: -0.2
    left_knee_pitch: 0.4
    left_ankle_pitch: -0.2
    left_ankle_roll: 0.0
    left_ankle_yaw: 0.0
    right_hip_yaw: 0.0
    right_hip_roll: 0.0
    right_hip_pitch: -0.2
    right_knee_pitch: 0.4
    right_ankle_pitch: -0.2
    right_ankle_roll: 0.0
    right_ankle_yaw: 0.0
  p_gains:
    left_hip_yaw: 0.0
    left_hip_roll: 0.0
    left_hip_pitch: 0.0
    left_knee_pitch: 0.0
    left_ankle_pitch: 0.0
    left_ankle_roll: 0.0
    left_ankle_yaw: 0.0
    right_hip_yaw: 0.0
    right_hip_roll: 0.0
    right_hip_pitch: 0.0
    right_knee_pitch: 0.0
    right_ankle_pitch: 0.0
    right_ankle_roll: 0.0
    right_ankle_yaw: 0.0

# IMU (nominal mounting; the simulator adds its own small misalignment error on top).
imu:
  link: imu
  parent_link: trunk
  position_m: [0.0, 0.0, 0.10]      # in the trunk frame (as in the URDF)
  rpy_rad: [0.0, 0.0, 0.0]
