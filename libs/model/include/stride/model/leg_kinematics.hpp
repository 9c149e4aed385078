// Analytic kinematics of a 6-DOF leg: hip yaw (z), hip roll (x), hip pitch (y), knee pitch (y),
// ankle pitch (y), ankle roll (x), the leg of the fused-angle paper's robot.
//
// Geometry assumptions, checked against the URDF when the leg is extracted (fromModel throws with
// the offending joint and distance when one fails):
//  - at q = 0 the joint axes in the trunk frame are +-z, +-x, +-y, +-y, +-y, +-x (signs are kept);
//  - the hip yaw, roll and pitch axes meet in one point H (the hip point);
//  - the ankle pitch and roll axes meet in one point A (the ankle point);
//  - H and A have the same lateral (y) coordinate at q = 0, i.e. the leg has no lateral offset
//    between the hip and ankle roll axes. Forward/vertical (x, z) offsets of thigh and shank are
//    handled exactly (general triangle), so are a rotated foot frame and any sole offset.
// A final check compares this closed-form model with the full RobotModel at random joint angles.
#pragma once

#include "stride/model/robot_model.hpp"

#include <array>
#include <string>

namespace stride::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Leg joint indices in the canonical leg order used by Vector6d leg angles.
enum LegJoint : int {
    kHipYaw = 0,
    kHipRoll = 1,
    kHipPitch = 2,
    kKneePitch = 3,
    kAnklePitch = 4,
    kAnkleRoll = 5,
};

struct LegJointNames {
    std::array<std::string, 6> names;  ///< canonical leg order
    /// "<prefix>hip_yaw", ..., "<prefix>ankle_roll" (the kid robot: prefix "left_" / "right_").
    static LegJointNames withPrefix(const std::string& prefix);
};

struct LegKinematicsParams {
    std::string trunk_link = "trunk";
    std::string foot_link;  ///< e.g. "left_foot"
    /// The sole point in the foot link frame. The kid robot's sole is 0.039 m below the ankle.
    Eigen::Vector3d sole_in_foot_m = Eigen::Vector3d(0.0, 0.0, -0.039);
    /// Tolerance of the geometry checks (axis directions in rad, axis distances in m).
    double tolerance = 1e-6;
};

/// The leg's geometry at q = 0, in the trunk frame.
struct LegGeometry {
    Eigen::Vector3d hip_point_m = Eigen::Vector3d::Zero();    ///< H
    Eigen::Vector2d thigh_xz_m = Eigen::Vector2d(0.0, -0.2);  ///< knee axis point - H, (x, z)
    Eigen::Vector2d shank_xz_m = Eigen::Vector2d(0.0, -0.2);  ///< A - knee axis point, (x, z)
    Eigen::Vector3d sole_from_ankle_m = Eigen::Vector3d(0.0, 0.0, -0.039);  ///< in the foot frame
    Eigen::Matrix3d foot_rot0 = Eigen::Matrix3d::Identity();  ///< foot frame in trunk at q = 0
    /// +1 when the URDF axis is +z/+x/+y as expected, -1 when it is the negative axis.
    std::array<double, 6> axis_sign{1, 1, 1, 1, 1, 1};
    /// Joint limits (rad) in canonical leg order, URDF signs.
    Vector6d lower_rad = Vector6d::Constant(-std::numeric_limits<double>::infinity());
    Vector6d upper_rad = Vector6d::Constant(std::numeric_limits<double>::infinity());
    /// Indices of the six joints in RobotModel's q (or -1 for a synthetic geometry).
    std::array<int, 6> q_index{-1, -1, -1, -1, -1, -1};

    double thighLength() const { return thigh_xz_m.norm(); }
    double shankLength() const { return shank_xz_m.norm(); }
    /// Maximum hip-to-ankle distance (straight knee in the sense of the triangle).
    double maxReach() const { return thighLength() + shankLength(); }
};

struct LegIkResult {
    Vector6d q = Vector6d::Zero();  ///< canonical leg order, URDF signs
    /// False when the hip-to-ankle distance was outside [|L1 - L2|, L1 + L2] and was clamped:
    /// the foot orientation is still exact, the sole is off by reach_error_m along the leg.
    bool reachable = true;
    double reach_error_m = 0.0;  ///< requested minus achieved hip-to-ankle distance
    bool within_limits = true;   ///< q inside the URDF joint limits (nothing is clamped to them)
};

class LegKinematics {
  public:
    explicit LegKinematics(const LegGeometry& geometry);
    /// Extracts and validates the leg geometry from a model; throws std::runtime_error naming the
    /// failed assumption.
    static LegKinematics fromModel(const RobotModel& model, const LegJointNames& joints,
                                   const LegKinematicsParams& params);

    const LegGeometry& geometry() const { return geometry_; }

    /// Sole pose (position and foot orientation) in the trunk frame.
    Eigen::Isometry3d forward(const Vector6d& q) const;
    /// Ankle point A in the trunk frame.
    Eigen::Vector3d anklePoint(const Vector6d& q) const;
    /// Closed-form inverse of forward(): sole pose in the trunk frame -> leg angles, wrapped to
    /// (-pi, pi]. Of the two knee solutions it returns the one bent forwards of the collinear
    /// (maximum reach) thigh-shank pose, i.e. knee >= 0 when thigh and shank are straight (as on
    /// the kid robot); a hyperextended knee comes back mirrored. Of the two ankle roll solutions
    /// it prefers the one within the joint limits, then the one with the smaller angles.
    LegIkResult inverse(const Eigen::Isometry3d& sole_in_trunk) const;
    /// Collinear thigh-shank knee angle (0 for straight links): the knee branch boundary.
    double straightKneeAngle() const { return alpha_thigh_ - alpha_shank_; }

    /// Copies leg angles in and out of a full RobotModel joint vector (needs q_index).
    Vector6d extract(const Eigen::VectorXd& q_full) const;
    void insert(const Vector6d& q_leg, Eigen::VectorXd& q_full) const;

  private:
    LegIkResult solve(const Eigen::Isometry3d& sole_in_trunk, double branch) const;

    LegGeometry geometry_;
    double alpha_thigh_ = 0.0;  // thigh / shank directions at q = 0 (pitch angle from -z)
    double alpha_shank_ = 0.0;
};

}  // namespace stride::model
