// Everything that makes a one-step trajectory q^d(s) (ReferenceGait's Bézier form) a valid
// periodic reference for the steering paper's controller (§3): evaluated on the model the
// controller runs. Used by the reference generating tool (as NLP constraints) and by the tests of
// the committed reference.
//   - periodicity through the impact map (eq. 7): q(0) = E q(1), q̇(0) = E I(q(1)) q̇(1);
//   - θ = q3 + q4/2 (eq. 8) strictly increasing;
//   - ZMP inside the sole, the stance foot pressed (F_z > 0), friction;
//   - the swing foot flat on the ground at the impact, clear of it in between.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/impact_map.hpp"
#include "stride/hzd/zmp_model.hpp"
#include "stride/robot/robot_yaml.hpp"

namespace stride::hzd {

/// The sole rectangle in the foot link frame (the plane z = −height).
struct SoleGeometry {
    double x_min_m = -0.07, x_max_m = 0.137;  ///< heel, toe
    double y_min_m = -0.05, y_max_m = 0.05;
    double height_m = 0.05925;  ///< ankle (foot frame origin) above the sole
    /// Smallest distance of p to the sole's edges (negative outside).
    double margin(const Eigen::Vector2d& p) const;
};

/// The sole of robot.yaml's foot box (foot_size_m, foot_centre_offset_m, sole_below_ankle_m):
/// the one home of the sole for the controller and the off-line tools.
SoleGeometry soleOf(const robot::BodyParams& body);

/// Heights of the four corners of the swing sole above the stance sole plane (heel-right,
/// heel-left, toe-right, toe-left order of the sole's x, y bounds).
Eigen::Vector4d swingCornerHeights(const model::RobotModel& model, const Eigen::VectorXd& q,
                                   int swing_link, int stance_link, const SoleGeometry& sole);

struct GaitSample {
    double s = 0.0;
    Eigen::VectorXd q, qd, qdd, tau;
    GroundWrench wrench;
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
    double theta = 0.0, theta_rate = 0.0;
    /// Swing sole centre relative to the stance sole centre (x, y, z), swing foot roll, pitch, yaw
    /// (stance frame).
    Eigen::Vector3d swing_position_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d swing_rpy_rad = Eigen::Vector3d::Zero();
    /// Velocity of the swing sole centre and angular velocity of the swing foot relative to the
    /// stance foot (stance frame): at s = 1 what the foot brings into the impact.
    Eigen::Vector3d swing_velocity_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d swing_angular_velocity_rad_s = Eigen::Vector3d::Zero();
    /// Heights of the four swing sole corners above the stance sole plane, and the lowest.
    Eigen::Vector4d swing_corner_heights_m = Eigen::Vector4d::Zero();
    double swing_lowest_corner_m = 0.0;
    Eigen::Vector2d torso_roll_pitch_rad = Eigen::Vector2d::Zero();
};

struct GaitImpact {
    Eigen::VectorXd position_residual;  ///< q(0) − E q(1)
    Eigen::VectorXd velocity_residual;  ///< q̇(0) − E I q̇(1)
    ImpactResult impact;
};

class GaitEvaluator {
  public:
    GaitEvaluator(const model::RobotModel& model, const BipedRoles& roles, const SoleGeometry& sole,
                  int torso_link);
    /// The trajectory with Bézier coefficients `alpha` (n × (M+1), left stance) and duration T at
    /// phase s.
    void sample(const Eigen::MatrixXd& alpha, double duration_s, double s, GaitSample& out) const;
    void impact(const Eigen::MatrixXd& alpha, double duration_s, GaitImpact& out) const;
    const SoleGeometry& sole() const { return sole_; }

  private:
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    SoleGeometry sole_;
    int torso_link_;
    ZmpModel zmp_;
    ImpactMap impact_;
};

}  // namespace stride::hzd
