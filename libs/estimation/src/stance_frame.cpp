#include "stride/estimation/stance_frame.hpp"

#include <cmath>
#include <stdexcept>

namespace stride::estimation {

StanceFrame::StanceFrame(const model::RobotModel& model, StanceFrameParams params)
    : model_(model), params_(std::move(params)) {
    if (!std::isfinite(params_.sole_below_ankle_m))
        throw std::invalid_argument("StanceFrameParams.sole_below_ankle_m must be finite");
    trunk_ = model_.linkIndex(params_.trunk_link);
    for (int f = 0; f < 2; ++f) {
        foot_[f] = model_.linkIndex(params_.foot_link[f]);
        ankle_[f] = model_.jointIndex(params_.ankle_pitch_joint[f]);
        knee_[f] = model_.jointIndex(params_.knee_joint[f]);
    }
}

void StanceFrame::reset() {
    out_ = StanceFrameOutput{};
}

Eigen::Isometry3d StanceFrame::soleInTrunk(const Eigen::VectorXd& q, int f) const {
    Eigen::Isometry3d t = model_.linkPose(q, foot_[f], trunk_);
    t.translation() += t.linear() * Eigen::Vector3d(0.0, 0.0, -params_.sole_below_ankle_m);
    return t;
}

const StanceFrameOutput& StanceFrame::update(const StanceFrameInput& in) {
    const int n = model_.numDofs();
    if (in.q.size() != n || in.qd.size() != n)
        throw std::invalid_argument("StanceFrame: q and qd need " + std::to_string(n) +
                                    " entries, got " + std::to_string(in.q.size()) + " and " +
                                    std::to_string(in.qd.size()));
    const int s = static_cast<int>(common::index(in.stance));
    const Eigen::Matrix3d r_odom_trunk = in.odom_from_trunk.normalized().toRotationMatrix();
    const Eigen::Isometry3d sole_trunk = soleInTrunk(in.q, s);  // trunk <- stance frame
    if (!out_.valid) {
        // Odometry origin on the ground below the trunk origin: the stance sole at its horizontal
        // offset from the trunk, at height 0.
        out_.stance_pos_odom_m = r_odom_trunk * sole_trunk.translation();
        out_.stance_pos_odom_m.z() = 0.0;
    } else if (in.stance != out_.stance) {
        // Legged odometry: the step from the old stance sole to the new one, by kinematics now.
        const Eigen::Isometry3d old_trunk = soleInTrunk(in.q, 1 - s);
        out_.stance_pos_odom_m +=
            r_odom_trunk * (sole_trunk.translation() - old_trunk.translation());
        ++out_.support_switches;
    }
    out_.stance = in.stance;
    out_.stance_quat_odom = Eigen::Quaterniond(r_odom_trunk * sole_trunk.linear()).normalized();
    const Eigen::Isometry3d trunk_in_stance = sole_trunk.inverse();
    out_.base_pos_stance_m = trunk_in_stance.translation();
    out_.base_quat_stance = Eigen::Quaterniond(trunk_in_stance.linear()).normalized();
    // Trunk origin velocity with the stance foot fixed: the Jacobian of the model rooted at the
    // foot link (its origin is the ankle; the stance frame differs by a constant offset, so
    // velocities in foot axes are the same).
    const Eigen::MatrixXd j = model_.frameJacobian(in.q, trunk_, foot_[s]);
    const Eigen::VectorXd v = j * in.qd;
    out_.base_vel_stance_m_s = v.head<3>();
    out_.base_ang_vel_stance_rad_s = v.tail<3>();
    // eq. (8): theta = q3 + q4 / 2, q3 = -ankle_pitch, q4 = -knee_pitch (URDF) of the stance leg.
    out_.theta_rad = -(in.q[ankle_[s]] + 0.5 * in.q[knee_[s]]);
    out_.theta_rate_rad_s = -(in.qd[ankle_[s]] + 0.5 * in.qd[knee_[s]]);
    out_.valid = true;
    return out_;
}

}  // namespace stride::estimation
