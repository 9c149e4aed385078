#pragma once
// Plain data exchanged with the simulator: servo commands and readings, IMU samples, ground truth.

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::sim {

// Every error the simulator raises (bad URDF, unknown names, bad arguments): the message says what
// was wrong, where, and what to do.
class SimError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Joint order of the kid-size robot (docs/CONTRIBUTING-helpers.md); the default of
// WorldParams::joint_names.
inline const std::vector<std::string>& kidJointNames() {
    static const std::vector<std::string> names = {
        "left_hip_yaw",        "left_hip_roll",      "left_hip_pitch",    "left_knee_pitch",
        "left_ankle_pitch",    "left_ankle_roll",    "right_hip_yaw",     "right_hip_roll",
        "right_hip_pitch",     "right_knee_pitch",   "right_ankle_pitch", "right_ankle_roll",
        "left_shoulder_pitch", "left_shoulder_roll", "left_elbow_pitch",  "right_shoulder_pitch",
        "right_shoulder_roll", "right_elbow_pitch"};
    return names;
}

// How an actuator is driven (SERVO_CMD mode per joint).
enum class ServoMode {
    kPosition,  // position servo: eq. (1) of the fused-angle paper on position_rad, p_gain
    kTorque,    // torque-controlled drive: applies torque_nm (clamped to the stall torque)
    kDamping,   // the drive's damping mode: -damping_nm_s_rad * qd, no other torque
};

// Setpoint of one actuator (what SERVO_CMD carries per joint).
struct ServoCommand {
    double position_rad = 0.0;    // q_d, eq. (1) of the fused-angle paper (kPosition)
    double p_gain = 0.0;          // K_p, servo firmware units (Dynamixel P gain) (kPosition)
    bool torque_enabled = false;  // false: limp, only friction acts (every mode)
    ServoMode mode = ServoMode::kPosition;
    double torque_nm = 0.0;         // kTorque: motor torque on the joint (+axis of the URDF)
    double damping_nm_s_rad = 0.0;  // kDamping: viscous damping of the drive, >= 0
};

// What the servo reports (what SERVO_STATE carries per joint).
struct ServoReading {
    double position_rad = 0.0;  // encoder reading (quantised)
    double velocity_rad_s = 0.0;
    double torque_nm = 0.0;  // the servo's own estimate: motor torque from the current
    double temperature_c = 0.0;
};

// One IMU sample in the IMU's own frame.
struct ImuReading {
    std::int64_t seq = 0;  // sample counter
    double time_s = 0.0;   // sample time (simulated)
    Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  // specific force: +g up at rest
    double temperature_c = 0.0;
};

struct FootTruth {
    Eigen::Vector3d sole_pos_m = Eigen::Vector3d::Zero();  // sole point below the ankle, world
    Eigen::Quaterniond sole_quat = Eigen::Quaterniond::Identity();  // foot frame orientation
    Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  // total ground contact force on the foot
    Eigen::Vector3d cop_m = Eigen::Vector3d::Zero();    // centre of pressure, world (0 if none)
    bool contact = false;                               // normal force above the threshold
    // The four bottom corners of the foot's collision box (the contact points P1..P4 of the
    // steering paper, Fig. 2): order rear-right, front-right, front-left, rear-left in the foot
    // frame; world positions and heights above the ground below them (negative: penetration).
    std::array<Eigen::Vector3d, 4> corner_pos_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::array<double, 4> corner_height_m{0.0, 0.0, 0.0, 0.0};
    int contact_points = 0;  // contact points with the ground carrying load in the last step
};

// Ground truth, for tests and plots only (SIM_TRUTH): no controller may read it.
struct Truth {
    double time_s = 0.0;
    Eigen::Vector3d base_pos_m = Eigen::Vector3d::Zero();  // trunk link origin, world
    Eigen::Quaterniond base_quat = Eigen::Quaterniond::Identity();
    Eigen::Vector3d base_lin_vel_m_s = Eigen::Vector3d::Zero();    // trunk origin velocity, world
    Eigen::Vector3d base_ang_vel_rad_s = Eigen::Vector3d::Zero();  // trunk frame
    Eigen::Vector3d base_ang_vel_world_rad_s = Eigen::Vector3d::Zero();  // world frame
    Eigen::Quaterniond imu_quat = Eigen::Quaterniond::Identity();  // IMU frame incl. mounting error
    Eigen::Vector3d com_pos_m = Eigen::Vector3d::Zero();           // whole-body CoM, world
    Eigen::Vector3d com_vel_m_s = Eigen::Vector3d::Zero();
    std::array<FootTruth, 2> feet;      // [0] left, [1] right
    std::vector<double> joint_pos_rad;  // true (unquantised) joint positions, joint order
    std::vector<double> joint_vel_rad_s;
    Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  // IMU errors in force
    Eigen::Vector3d gyro_scale = Eigen::Vector3d::Ones();
    double imu_temperature_c = 0.0;
    bool fallen = false;
    double ground_height_m = 0.0;  // terrain height under the trunk origin
    bool trunk_held = false;
};

}  // namespace stride::sim
