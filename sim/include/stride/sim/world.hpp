#pragma once
// The simulated robot below the servo bus: a Bullet (double precision) btMultiBody built from a
// URDF, position-controlled servos (servo_model.hpp), an IMU (imu_model.hpp), foot-ground contact,
// pushes, terrain and a kinematic trunk hold. Pure library: no LCM, no clock, no I/O besides
// reading the URDF; fixed steps; the same inputs give bit-identical outputs.
//
// Bullet is kept out of this header so that users need neither its headers nor its
// BT_USE_DOUBLE_PRECISION define.

#include "stride/sim/imu_model.hpp"
#include "stride/sim/robot_description.hpp"
#include "stride/sim/servo_model.hpp"
#include "stride/sim/types.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace stride::sim {

struct SolverParams {
    double time_step_s = 0.001;  // one World::step()
    // Bullet steps per World::step(), each time_step_s / substeps long, the servo efforts
    // (commanded torque, friction, damping) re-evaluated before each under the same command. A
    // rigid contact's impact is resolved within one Bullet step and its penetration corrected by
    // contact_erp of it per step: a foot landing at 2 m/s sinks 2 mm in a 1 ms step and is pushed
    // back out with energy the real (eq. 7) inelastic impact does not have. 1: one step, as before.
    int substeps = 1;
    int solver_iterations = 50;  // sequential-impulse iterations per step
    double contact_erp = 0.2;    // share of the penetration removed per step (m_erp2; split
                                 // impulse does nothing for multibodies)
    double friction_erp = 0.2;
    double joint_limit_erp = 0.2;  // m_erp, used by the joint limit constraints
    double linear_slop_m = 1e-4;   // penetration tolerated without correction
    double warmstarting_factor = 0.85;
    // Solver stops early once the squared velocity residual is below this (0: always all
    // iterations). Still deterministic: the same state gives the same number of iterations.
    double residual_threshold = 0.0;
    double link_linear_damping = 0.0;  // btMultiBody air drag; Bullet's default is 0.04
    double link_angular_damping = 0.0;
    double max_joint_velocity_rad_s = 50.0;  // Bullet's per-coordinate safety clamp
    // The servo spring is explicit, so a joint whose moved inertia I is small goes unstable once
    // K_c V_B K_p dt^2 / I nears 2 (the real servo's rotor inertia, which Bullet cannot model,
    // prevents that). Stiffness is capped at this factor times I_min / dt^2, with I_min a lower
    // bound of the inertia the joint moves. With 1.0 only the ankles above p_gain ~130 are
    // affected; 0 disables the cap.
    double servo_stiffness_limit = 1.0;
};

// Ground contact model. Rigid: Bullet's hard contact (LCP-like, penetration corrected by
// SolverParams::contact_erp), the steering paper's rigid ground (§6.2). Soft: a compliant ground,
// a spring-damper at every contact point (the penalty-based contact of the steering paper's
// §6.3 [31]), normal force = soft_stiffness_n_m * penetration + soft_damping_n_s_m * its rate,
// implicit in Bullet's solver (contact ERP/CFM from k and c), friction as on the rigid ground.
enum class GroundModel { kRigid, kSoft };
const char* toString(GroundModel m);

struct ContactParams {
    GroundModel ground_model = GroundModel::kRigid;
    // Per contact point (a foot standing flat has four, its corners): a 41 kg robot in double
    // support sinks 400 N / (8 x 4e4 N/m) = 1.25 mm, in single support 2.5 mm.
    double soft_stiffness_n_m = 4.0e4;
    // Per contact point; ~0.7 of critical for a quarter of the adult robot on one point.
    double soft_damping_n_s_m = 8.0e2;
    double ground_friction = 1.0;  // Bullet multiplies the two bodies' coefficients
    double link_friction = 1.0;
    double restitution = 0.0;
    double collision_margin_m = 0.001;  // boxes shrink by it internally; keep small for the feet
    double contact_force_threshold_n = 1.0;  // normal force above which a foot is "in contact"
    bool friction_anchors = true;  // feet: fewer slips of the contact points while standing
    bool self_collision = true;    // between different limbs only (legs, arms), never the trunk
};

struct FallParams {
    double min_trunk_height_m = 0.25;  // trunk origin above the ground below this: fallen
    double max_tilt_rad = 1.0472;      // trunk z axis tilted more than this (60 deg): fallen
};

struct TerrainParams {
    double step_height_m = 0.0;  // floor height for x >= step_x_m (0: flat); may be negative
    double step_x_m = 0.5;
    double slope_rad = 0.0;  // the whole floor rises by tan(slope) per metre of x
};

// A start in motion (a walking gait's step start) instead of standing at rest: the joints at
// WorldParams::initial_joint_positions_rad moving with joint_velocities_rad_s, foot stance_foot
// flat on the floor at rest with its frame at initial_base_xy_yaw (World::placeOnFoot). With
// hold_until_torque_command the state is held (re-placed after every step, time and sensors
// running) until the first servo command with a torque-mode joint and at least min_hold_s: the
// controller's pipeline (drivers, estimator) fills up and the feet's contacts are established
// before the robot moves, as a robot held at its start would be.
struct InitialMotion {
    bool enabled = false;
    std::vector<double> joint_velocities_rad_s;  // joint order
    int stance_foot = 0;                         // index into foot_links
    bool hold_until_torque_command = true;
    double min_hold_s = 0.02;
    // The stance sole this deep in the floor (m): Bullet's box contact finds no point at zero
    // depth; standing, the sole settles ~0.1 mm deep on the rigid ground.
    double sole_penetration_m = 2e-4;
};

struct WorldParams {
    std::string urdf_path;
    // Joint order of every joint-indexed vector; each must be a revolute joint of the URDF, and
    // every movable URDF joint must be listed.
    std::vector<std::string> joint_names = kidJointNames();
    // Per joint, in joint_names order; empty: ServoParams{} for every joint.
    std::vector<ServoParams> servos;
    double battery_voltage_v = 15.0;  // V_B of eq. (1)
    ImuParams imu;
    std::string imu_link = "imu";
    std::array<std::string, 2> foot_links = {"left_foot", "right_foot"};
    Eigen::Vector3d sole_offset_m = Eigen::Vector3d(0.0, 0.0, -0.039);  // in the foot frame
    Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);
    SolverParams solver;
    ContactParams contact;
    FallParams fall;
    TerrainParams terrain;
    std::vector<double> initial_joint_positions_rad;                // empty: zero pose
    Eigen::Vector3d initial_base_xy_yaw = Eigen::Vector3d::Zero();  // x, y, yaw of the trunk
                                                                    // (of the foot: InitialMotion)
    InitialMotion initial_motion;
    std::uint64_t seed = 1;  // IMU noise
};

class World {
  public:
    // Loads the URDF and places the robot standing (reset() with the initial pose). Throws
    // SimError for a missing or malformed URDF, unknown or missing joint names, unknown IMU or
    // foot links, or out-of-range parameters.
    explicit World(const WorldParams& params);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    std::size_t numJoints() const;
    const std::vector<std::string>& jointNames() const;
    // Index of a joint name, or SimError.
    std::size_t jointIndex(const std::string& name) const;
    const RobotDescription& description() const;
    const WorldParams& params() const;
    double totalMass() const;

    // All servo setpoints, in joint order (size numJoints()); they hold until changed. Throws
    // SimError on a size mismatch or a non-finite value. Initially every servo is limp. A torque
    // mode command ends the InitialMotion hold.
    void setServoCommand(const std::vector<ServoCommand>& commands);
    void setServoCommand(std::size_t joint, const ServoCommand& command);
    void setBatteryVoltage(double volts);
    double batteryVoltage() const;

    // Advances by one fixed step (SolverParams::time_step_s), or n of them.
    void step();
    void step(int n);
    double time_s() const;
    std::int64_t stepCount() const;
    double timeStep_s() const;

    // Readings after the last step (servos: encoder position, velocity, torque estimate from the
    // motor current (drive torque less back-EMF), winding temperature; IMU: one sample per step).
    std::vector<ServoReading> servos() const;
    ImuReading imu() const;
    ImuModel& imuModel();
    Truth truth() const;
    // World pose of any URDF link frame (merged fixed links included).
    Eigen::Isometry3d linkPose(const std::string& link) const;

    // Force (world frame, N) at a point given in the URDF frame of `link`, for duration_s
    // (rounded to whole steps, at least one). Several pushes add up.
    void applyPush(const std::string& link, const Eigen::Vector3d& force_world_n,
                   const Eigen::Vector3d& point_link_m, double duration_s);

    // Replaces the floor: a step of step_height_m for x >= step_x_m and/or a slope about y.
    void setTerrain(double step_height_m, double step_x_m, double slope_rad);
    // Switches the ground contact model (ContactParams::soft_* give the soft ground's
    // stiffness and damping); the floor geometry stays.
    void setGroundModel(GroundModel model);
    GroundModel groundModel() const;
    double groundHeight(double x_m, double y_m) const;

    // Holds the trunk kinematically at pos / rpy (R = Rz * Ry * Rx), moving from there with the
    // given constant world-frame velocities; the joints keep being simulated (servos, gravity).
    // Calling again re-targets; enable = false releases the trunk with the hold velocity.
    void holdTrunk(bool enable, const Eigen::Vector3d& pos_m, const Eigen::Vector3d& rpy_rad,
                   const Eigen::Vector3d& lin_vel_m_s = Eigen::Vector3d::Zero(),
                   const Eigen::Vector3d& ang_vel_rad_s = Eigen::Vector3d::Zero());
    // Holds the trunk and moves it from where it is now to pos / rpy (R = Rz * Ry * Rx) at constant
    // linear and angular velocity over duration_s (> 0), so that the IMU sees the motion (a plain
    // holdTrunk to a new pose is a teleport). The hold keeps that velocity until re-targeted.
    void moveHeldTrunk(const Eigen::Vector3d& pos_m, const Eigen::Vector3d& rpy_rad,
                       double duration_s);
    bool trunkHeld() const;
    // The InitialMotion hold is on (no torque command yet).
    bool initialMotionHeld() const;

    // Places the robot in joint pose q (joint order), at rest, standing on the floor below
    // base_xy_yaw (lowest collision point touching the floor, no drop). Releases a trunk hold and
    // ends pushes; servo commands, time, IMU and servo temperatures carry on.
    void reset(const std::vector<double>& joint_positions_rad,
               const Eigen::Vector3d& base_xy_yaw = Eigen::Vector3d::Zero());

    // Places the robot in joint pose q moving with joint rates qd (joint order) with foot `foot`
    // (0: foot_links[0], 1: foot_links[1]) flat on the floor at rest, its frame at foot_xy_yaw
    // (x, y, yaw), the trunk moving so that this foot does not: the state of a walking robot at a
    // step start (a gait's post-impact state). Other links may touch or cross the floor; the
    // caller gives a consistent pose. Releases a trunk hold and ends pushes, as reset().
    void placeOnFoot(const std::vector<double>& joint_positions_rad,
                     const std::vector<double>& joint_velocities_rad_s, int foot,
                     const Eigen::Vector3d& foot_xy_yaw = Eigen::Vector3d::Zero());

    struct Impl;

  private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace stride::sim
