#include "stride/control/pd_gravity_hold.hpp"

#include <cmath>
#include <stdexcept>

namespace stride::control {

namespace {
void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("PdGravityHoldParams: " + what);
}
}  // namespace

void validate(const PdGravityHoldParams& p, int n) {
    require(std::isfinite(p.gravity_m_s2) && p.gravity_m_s2 >= 0.0,
            "gravity_m_s2 must be finite and >= 0");
    require(!p.support_links.empty(), "support_links must name at least one link");
    for (const auto* v : {&p.stiffness_nm_rad, &p.damping_nm_s_rad}) {
        const char* name = v == &p.stiffness_nm_rad ? "stiffness_nm_rad" : "damping_nm_s_rad";
        require(v->empty() || static_cast<int>(v->size()) == n,
                std::string(name) + " has " + std::to_string(v->size()) + " entries for " +
                    std::to_string(n) + " joints");
        for (double g : *v)
            require(std::isfinite(g) && g >= 0.0, std::string(name) + " must be finite, >= 0");
    }
}

PdGravityHold::PdGravityHold(const model::RobotModel& model, PdGravityHoldParams params,
                             const Eigen::VectorXd& hold_q)
    : model_(model), params_(std::move(params)) {
    const int n = model.numDofs();
    validate(params_, n);
    if (hold_q.size() != n || !hold_q.allFinite())
        throw std::invalid_argument("PdGravityHold: hold pose must have " + std::to_string(n) +
                                    " finite joint positions");
    trunk_ = model.linkIndex(params_.trunk_link);
    for (const auto& l : params_.support_links) supports_.push_back(model.linkIndex(l));
    const auto gains = [n](const std::vector<double>& v) {
        return v.empty() ? Eigen::VectorXd::Zero(n)
                         : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), n));
    };
    out_.position_rad = hold_q;
    out_.velocity_rad_s = Eigen::VectorXd::Zero(n);
    out_.stiffness_nm_rad = gains(params_.stiffness_nm_rad);
    out_.damping_nm_s_rad = gains(params_.damping_nm_s_rad);
    out_.feedforward_torque_nm = Eigen::VectorXd::Zero(n);
    out_.torque_nm = Eigen::VectorXd::Zero(n);
}

Eigen::VectorXd PdGravityHold::gravityTorques(const PdGravityHoldInput& in) const {
    const int n = model_.numDofs();
    if (in.q.size() != n || in.support.size() != static_cast<Eigen::Index>(supports_.size()))
        throw std::invalid_argument("PdGravityHold: input has " + std::to_string(in.q.size()) +
                                    " joints and " + std::to_string(in.support.size()) +
                                    " support coefficients, expected " + std::to_string(n) +
                                    " and " + std::to_string(supports_.size()));
    const Eigen::Quaterniond r =
        params_.use_attitude ? in.world_from_trunk.normalized() : Eigen::Quaterniond::Identity();
    const Eigen::Vector3d g_trunk = model::RobotModel::gravityInFrame(r, params_.gravity_m_s2);
    double sum = 0.0;
    for (Eigen::Index k = 0; k < in.support.size(); ++k)
        if (in.support[k] > 0.0 && std::isfinite(in.support[k])) sum += in.support[k];
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
    if (!(sum > 0.0)) return tau;
    for (std::size_t k = 0; k < supports_.size(); ++k) {
        const double c = in.support[static_cast<Eigen::Index>(k)];
        if (!(c > 0.0) || !std::isfinite(c)) continue;
        // The gravity model is linear in g: weighting the torques = weighting the gravity.
        const Eigen::Vector3d g =
            (c / sum) * (model_.linkPose(in.q, trunk_, supports_[k]).linear() * g_trunk);
        tau += model_.gravityTorques(supports_[k], in.q, g);
    }
    return tau;
}

const PdGravityHoldOutput& PdGravityHold::step(const PdGravityHoldInput& in,
                                               const Eigen::VectorXd& qd) {
    out_.feedforward_torque_nm = gravityTorques(in);
    const Eigen::VectorXd v = qd.size() == in.q.size() ? qd : Eigen::VectorXd::Zero(in.q.size());
    out_.torque_nm = out_.feedforward_torque_nm +
                     out_.stiffness_nm_rad.cwiseProduct(out_.position_rad - in.q) -
                     out_.damping_nm_s_rad.cwiseProduct(v);
    return out_;
}

}  // namespace stride::control
