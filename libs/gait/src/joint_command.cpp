#include "stride/gait/joint_command.hpp"

#include <stdexcept>

namespace stride::gait {

JointCommandFilter::JointCommandFilter(const JointCommandParams& params,
                                       const Eigen::VectorXd& start_rad,
                                       const std::array<double, 18>& start_compliance)
    : params_(params),
      start_pose_(JointPose::fromVector(start_rad)),
      start_compliance_(start_compliance),
      q_prev_(start_rad),
      qd_prev_(Eigen::VectorXd::Zero(start_rad.size())) {
    if (params_.startup_blend_s < 0.0 || params_.acceleration_filter_s < 0.0)
        throw std::invalid_argument("JointCommandParams: times must be >= 0");
    out_.position_rad = start_rad;
    out_.velocity_rad_s = qd_prev_;
    out_.acceleration_rad_s2 = Eigen::VectorXd::Zero(start_rad.size());
    out_.compliance = start_compliance;
}

const JointCommandOutput& JointCommandFilter::step(const JointCommandInput& in) {
    const double dt = in.dt_s;
    const double sb =
        params_.startup_blend_s > 0.0 ? in.since_start_s / params_.startup_blend_s : 1.0;
    out_.startup_blend = sb;
    out_.position_rad =
        sb >= 1.0 ? in.pose.toVector() : blendJoint(start_pose_, in.pose, sb).toVector();
    out_.velocity_rad_s = (out_.position_rad - q_prev_) / dt;
    // First-order low-pass, discretised with the cycle's own dt.
    const double a =
        params_.acceleration_filter_s > 0.0 ? dt / (params_.acceleration_filter_s + dt) : 1.0;
    out_.acceleration_rad_s2 +=
        a * ((out_.velocity_rad_s - qd_prev_) / dt - out_.acceleration_rad_s2);
    q_prev_ = out_.position_rad;
    qd_prev_ = out_.velocity_rad_s;
    for (std::size_t i = 0; i < 18; ++i)
        out_.compliance[i] =
            sb >= 1.0
                ? in.compliance[i]
                : start_compliance_[i] + smoothstep(sb) * (in.compliance[i] - start_compliance_[i]);
    return out_;
}

}  // namespace stride::gait
