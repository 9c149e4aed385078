#include "stride/hzd/gait_evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "stride/hzd/reference_gait.hpp"

namespace stride::hzd {
namespace {

// Roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Vector3d rpy(const Eigen::Matrix3d& R) {
    return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
            std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace

SoleGeometry soleOf(const robot::BodyParams& body) {
    const auto& size = body.foot_size_m;
    const auto& centre = body.foot_centre_offset_m;
    SoleGeometry s;
    s.x_min_m = centre[0] - 0.5 * size[0];
    s.x_max_m = centre[0] + 0.5 * size[0];
    s.y_min_m = centre[1] - 0.5 * size[1];
    s.y_max_m = centre[1] + 0.5 * size[1];
    s.height_m = body.sole_below_ankle_m;
    return s;
}

double SoleGeometry::margin(const Eigen::Vector2d& p) const {
    return std::min({p.x() - x_min_m, x_max_m - p.x(), p.y() - y_min_m, y_max_m - p.y()});
}

Eigen::Vector4d swingCornerHeights(const model::RobotModel& model, const Eigen::VectorXd& q,
                                   int swing_link, int stance_link, const SoleGeometry& sole) {
    const Eigen::Isometry3d sw = model.linkPose(q, swing_link, stance_link);
    Eigen::Vector4d h;
    int c = 0;
    for (double x : {sole.x_min_m, sole.x_max_m}) {
        for (double y : {sole.y_min_m, sole.y_max_m}) {
            h[c++] = (sw * Eigen::Vector3d(x, y, -sole.height_m)).z() + sole.height_m;
        }
    }
    return h;
}

GaitEvaluator::GaitEvaluator(const model::RobotModel& model, const BipedRoles& roles,
                             const SoleGeometry& sole, int torso_link)
    : model_(model),
      roles_(roles),
      sole_(sole),
      torso_link_(torso_link),
      zmp_(model, sole.height_m),
      impact_(model) {}

void GaitEvaluator::sample(const Eigen::MatrixXd& alpha, double T, double s,
                           GaitSample& out) const {
    const StanceRoles& r = roles_.roles(common::Side::kLeft);
    out.s = s;
    bezier(alpha, s, out.q, out.qd, out.qdd);
    out.qd /= T;
    out.qdd /= T * T;
    const Eigen::Vector3d g(0.0, 0.0, -model::kStandardGravity_m_s2);
    out.wrench = zmp_.wrench(r.stance_foot_link, out.q, out.qd, out.qdd, g, &out.tau);
    out.zmp = zmp_.zmp(out.wrench);
    out.theta = r.theta_coeff.dot(out.q);
    out.theta_rate = r.theta_coeff.dot(out.qd);
    const Eigen::Isometry3d sw = model_.linkPose(out.q, r.swing_foot_link, r.stance_foot_link);
    const Eigen::Vector3d centre(0.5 * (sole_.x_min_m + sole_.x_max_m),
                                 0.5 * (sole_.y_min_m + sole_.y_max_m), -sole_.height_m);
    out.swing_position_m = sw * centre - centre;
    out.swing_rpy_rad = rpy(sw.linear());
    const Eigen::Matrix<double, 6, 1> twist =
        model_.frameJacobian(out.q, r.swing_foot_link, r.stance_foot_link, centre) * out.qd;
    out.swing_velocity_m_s = twist.head<3>();
    out.swing_angular_velocity_rad_s = twist.tail<3>();
    out.swing_corner_heights_m =
        swingCornerHeights(model_, out.q, r.swing_foot_link, r.stance_foot_link, sole_);
    out.swing_lowest_corner_m = out.swing_corner_heights_m.minCoeff();
    const Eigen::Vector3d t = rpy(model_.linkPose(out.q, torso_link_, r.stance_foot_link).linear());
    out.torso_roll_pitch_rad = t.head<2>();
}

void GaitEvaluator::impact(const Eigen::MatrixXd& alpha, double T, GaitImpact& out) const {
    const StanceRoles& r = roles_.roles(common::Side::kLeft);
    const Eigen::MatrixXd& E = roles_.legExchange();
    Eigen::VectorXd q0, qd0, qdd0, q1, qd1, qdd1;
    bezier(alpha, 0.0, q0, qd0, qdd0);
    bezier(alpha, 1.0, q1, qd1, qdd1);
    qd0 /= T;
    qd1 /= T;
    // Left stance ends with the right foot landing (eq. 7); the next step is the mirror image.
    impact_.compute(q1, qd1, r.stance_foot_link, r.swing_foot_link, out.impact);
    out.position_residual = q0 - E * q1;
    out.velocity_residual = qd0 - E * out.impact.qd_plus;
}

}  // namespace stride::hzd
