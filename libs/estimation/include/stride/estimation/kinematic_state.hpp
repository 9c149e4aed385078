// Kinematic state for the step planner: CoM position and velocity relative to the support foot
// sole, the divergent component of motion (DCM) xi = x + xdot / omega0 with omega0 = sqrt(g / z0)
// (LIPM), the support foot and foot contacts, from joint positions and the estimated trunk
// orientation only (no foot force sensors).
//
// Frame ("tilt frame"): world-aligned in pitch and roll but yawed with the trunk, i.e. the trunk
// orientation with its fused yaw removed: R_tilt = Rz(-psi) R(q). Vectors from the kinematic tree
// (trunk coordinates) are rotated by R_tilt, so z is vertical and x points along the trunk's
// heading.
//
// Support foot: the foot whose sole is lower in the tilt frame; it switches only once the other
// sole is lower by more than support_hysteresis_m, so double support does not chatter. Contact: a
// sole within contact_height_m of the lower sole.
// Velocity: the position difference over dt with both samples expressed relative to the current
// support foot (so a support switch causes no jump), low-passed with velocity_time_constant_s.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/common/side.hpp"

#include "stride/model/robot_model.hpp"

namespace stride::estimation {

struct KinematicStateParams {
    double gravity_m_s2 = 9.80665;
    double com_height_m = 0.0;  ///< z0 of omega0 = sqrt(g / z0); <= 0: the CoM height above the
                                ///< sole in the zero-tilt nominal pose given to the constructor
    double sole_below_ankle_m = 0.039;       ///< sole point (0, 0, -this) in the foot link frame
    double support_hysteresis_m = 0.005;     ///< the other sole must be this much lower to switch
    double contact_height_m = 0.01;          ///< a sole this close to the lower one is in contact
    double velocity_time_constant_s = 0.02;  ///< first-order low-pass of the CoM velocity; 0: raw
    double max_dt_s = 0.1;                   ///< longer gaps restart the velocity estimate

    // The keys of the state_estimator config section kinematics (common::readParams;
    // sole_below_ankle_m comes from robot.yaml).
    template <class V>
    void describe(V& v) {
        v.param("com_height_m", com_height_m, {0.0, 5.0}, "m",
                "z0 of omega0 = sqrt(g / z0); 0: the CoM height of the halt pose");
        v.param("support_hysteresis_m", support_hysteresis_m, {0.0, 0.2}, "m",
                "the other sole must be this much lower to become the support foot");
        v.param("contact_height_m", contact_height_m, {0.0, 0.2}, "m",
                "a sole this close to the lower one is in contact");
        v.param("velocity_time_constant_s", velocity_time_constant_s, {0.0, 10.0}, "s",
                "first-order low-pass of the CoM velocity; 0: raw");
    }
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const KinematicStateParams& p);

/// Transition alias: the side type is common::Side (side.hpp).

struct KinematicStateOutput {
    Eigen::Vector3d com_pos_m = Eigen::Vector3d::Zero();  ///< CoM - support sole, tilt frame
    Eigen::Vector3d com_vel_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d dcm_m = Eigen::Vector3d::Zero();  ///< x, y: xi = x + xdot / omega0; z: CoM z
    double omega0_rad_s = 0.0;
    double trunk_height_m = 0.0;  ///< trunk origin above the support sole
    common::Side support_foot = common::Side::kLeft;
    bool contact_left = false;
    bool contact_right = false;
    Eigen::Vector3d sole_left_m = Eigen::Vector3d::Zero();   ///< sole points relative to the trunk
    Eigen::Vector3d sole_right_m = Eigen::Vector3d::Zero();  ///< origin, tilt frame
    /// Sole points in trunk coordinates (pure kinematics, no orientation estimate).
    Eigen::Vector3d sole_in_trunk_m[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    bool valid = false;  ///< false until the first update
};

class KinematicState {
  public:
    /// `model` must outlive this object; its q order is the joint order of update(). Uses links
    /// "left_foot" / "right_foot" unless named otherwise. `nominal_q` (model order) sets z0 when
    /// params.com_height_m <= 0. Throws std::invalid_argument / std::out_of_range naming the
    /// problem (bad params, unknown link, wrong q size).
    KinematicState(const model::RobotModel& model, const KinematicStateParams& params,
                   const Eigen::VectorXd& nominal_q,
                   const std::string& left_foot_link = "left_foot",
                   const std::string& right_foot_link = "right_foot");

    /// One update: joint positions (model order) and trunk orientation (world <- trunk) at a time
    /// dt_s after the previous update (<= 0 or > max_dt_s: velocity restarts at zero).
    const KinematicStateOutput& update(double dt_s, const Eigen::VectorXd& q,
                                       const Eigen::Quaterniond& trunk_orientation);
    const KinematicStateOutput& output() const { return out_; }
    double omega0() const { return omega0_; }
    double comHeight() const { return z0_; }
    void reset();

    /// The rotation R_tilt (tilt frame <- trunk) of a trunk orientation: fused yaw removed.
    static Eigen::Matrix3d tiltRotation(const Eigen::Quaterniond& trunk_orientation);

  private:
    const model::RobotModel& model_;
    KinematicStateParams params_;
    int left_ = -1, right_ = -1;
    double z0_ = 0.0;
    double omega0_ = 0.0;
    bool have_prev_ = false;
    Eigen::Vector3d prev_com_ = Eigen::Vector3d::Zero();  // tilt frame, relative to trunk origin
    Eigen::Vector3d prev_sole_[2];
    KinematicStateOutput out_;
};

}  // namespace stride::estimation
