#include "stride/model/feed_forward_torques.hpp"

#include <cmath>
#include <stdexcept>

namespace stride::model {

FeedForwardTorques::FeedForwardTorques(const RobotModel& model, FeedForwardTorqueParams params)
    : model_(&model), params_(std::move(params)) {
    trunk_ = model.linkIndex(params_.trunk_link);
    for (const std::string& name : params_.support_links)
        support_roots_.push_back(model.linkIndex(name));
}

Eigen::VectorXd FeedForwardTorques::supportGravityTorques(int k, const Eigen::VectorXd& q) const {
    const int root = support_roots_.at(static_cast<size_t>(k));
    // Gravity fixed relative to the trunk, rotated into the support root frame.
    const Eigen::Vector3d g =
        model_->linkPose(q, trunk_, root).linear() * params_.gravity_in_trunk_m_s2;
    return model_->gravityTorques(root, q, g);
}

Eigen::VectorXd FeedForwardTorques::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& qdd,
                                            const Eigen::VectorXd& support_coefficients) const {
    Eigen::VectorXd tau;
    compute(q, qd, qdd, support_coefficients, tau);
    return tau;
}

void FeedForwardTorques::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd,
                                 const Eigen::VectorXd& support_coefficients,
                                 Eigen::VectorXd& tau) const {
    if (support_coefficients.size() != numSupports()) {
        throw std::invalid_argument("FeedForwardTorques: got " +
                                    std::to_string(support_coefficients.size()) +
                                    " support coefficients, expected " +
                                    std::to_string(numSupports()) + " (one per support link)");
    }
    const int n = model_->numDofs();
    if (params_.inertial_enabled) {
        model_->inverseDynamics(trunk_, q, qd, qdd, Eigen::Vector3d::Zero(), tau);
    } else {
        tau.setZero(n);
    }
    if (!params_.gravity_enabled) return;
    double sum = 0.0;
    for (int k = 0; k < numSupports(); ++k) {
        const double c = support_coefficients[k];
        if (c > 0.0 && std::isfinite(c)) sum += c;
    }
    if (!(sum > 0.0)) return;
    // The gravity model is linear in g: weighting the torques = weighting the gravity vector.
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd tk;
    for (int k = 0; k < numSupports(); ++k) {
        const double c = support_coefficients[k];
        if (!(c > 0.0) || !std::isfinite(c)) continue;
        const int root = support_roots_[static_cast<size_t>(k)];
        const Eigen::Vector3d g = (c / sum) * (model_->linkPose(q, trunk_, root).linear() *
                                               params_.gravity_in_trunk_m_s2);
        model_->inverseDynamics(root, q, zero, zero, g, tk);
        tau += tk;
    }
}

}  // namespace stride::model
