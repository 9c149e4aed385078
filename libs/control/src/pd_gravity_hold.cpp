#include "stride/control/pd_gravity_hold.hpp"

#include <algorithm>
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
    require(p.support_links.size() == 2, "support_links must name the two feet");
    require(std::isfinite(p.sole_below_ankle_m), "sole_below_ankle_m must be finite");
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
    const auto on = [&](int k) { return in.support[k] > 0.0 && std::isfinite(in.support[k]); };
    if (!on(0) && !on(1)) return Eigen::VectorXd::Zero(n);
    using Ref = PdGravityHoldParams::GravityReference;
    Eigen::Vector3d g_trunk;
    if (params_.gravity_reference == Ref::kFeetFlat) {
        // Vertical of the foot on the ground (the first in double support).
        const int foot = supports_[on(0) ? 0 : 1];
        g_trunk = model_.linkPose(in.q, foot, trunk_).linear() *
                  Eigen::Vector3d(0.0, 0.0, -params_.gravity_m_s2);
    } else {
        const Eigen::Quaterniond r = params_.gravity_reference == Ref::kAttitude
                                         ? in.world_from_trunk.normalized()
                                         : Eigen::Quaterniond::Identity();
        g_trunk = model::RobotModel::gravityInFrame(r, params_.gravity_m_s2);
    }
    if (!on(0) || !on(1)) return rootedOn(on(0) ? 0 : 1, in.q, g_trunk, 0.0);
    // Double support: the weight share of foot 1 that puts the resultant of the two sole forces
    // under the CoM (on the line between the soles), from foot 0's frame.
    const int f0 = supports_[0];
    const Eigen::Vector3d sole(0.0, 0.0, -params_.sole_below_ankle_m);
    const Eigen::Vector3d g = model_.linkPose(in.q, trunk_, f0).linear() * g_trunk;
    if (!(g.norm() > 0.0)) return Eigen::VectorXd::Zero(n);
    const Eigen::Vector3d down = g.normalized();
    const auto horizontal = [&](const Eigen::Vector3d& v) {
        return Eigen::Vector3d(v - v.dot(down) * down);
    };
    const Eigen::Vector3d d = horizontal(model_.linkPose(in.q, supports_[1], f0) * sole - sole);
    const Eigen::Vector3d c = horizontal(model_.centerOfMass(in.q, f0) - sole);
    const double share1 =
        d.squaredNorm() > 1e-12 ? std::clamp(c.dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.5;
    // Rooted on either foot with the other's force, the residual moment (the CoM off that line)
    // falls on the root; the mean of the two puts half of it on each foot.
    return 0.5 * (rootedOn(0, in.q, g_trunk, share1) + rootedOn(1, in.q, g_trunk, 1.0 - share1));
}

Eigen::VectorXd PdGravityHold::rootedOn(int k, const Eigen::VectorXd& q,
                                        const Eigen::Vector3d& g_trunk, double other_share) const {
    const int root = supports_[static_cast<std::size_t>(k)];
    const Eigen::Vector3d g = model_.linkPose(q, trunk_, root).linear() * g_trunk;
    Eigen::VectorXd tau = model_.gravityTorques(root, q, g);
    if (other_share <= 0.0) return tau;
    // The other foot's vertical force f at its sole point takes J^T f off the joints (J: the
    // sole's point Jacobian in the root frame).
    const int other = supports_[static_cast<std::size_t>(1 - k)];
    const Eigen::Vector3d sole(0.0, 0.0, -params_.sole_below_ankle_m);
    const Eigen::Vector3d f = -other_share * model_.totalMass() * g;  // upward
    tau -= model_.frameJacobian(q, other, root, sole).topRows<3>().transpose() * f;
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

void assignJointGains(const std::vector<std::string>& joint_names,
                      const std::vector<JointGainSet>& sets, PdGravityHoldParams& p) {
    const std::size_t nj = joint_names.size();
    p.stiffness_nm_rad.assign(nj, -1.0);  // < 0: not assigned yet
    p.damping_nm_s_rad.assign(nj, 0.0);
    for (const auto& set : sets) {
        for (const auto& j : set.joints) {
            const auto it = std::find(joint_names.begin(), joint_names.end(), j);
            if (it == joint_names.end())
                throw std::invalid_argument("'" + j + "' is not a joint of the robot");
            const auto i = static_cast<std::size_t>(it - joint_names.begin());
            if (p.stiffness_nm_rad[i] >= 0.0)
                throw std::invalid_argument("'" + j + "' is in two entries");
            p.stiffness_nm_rad[i] = set.stiffness_nm_rad;
            p.damping_nm_s_rad[i] = set.damping_nm_s_rad;
        }
    }
    for (std::size_t i = 0; i < nj; ++i) {
        if (p.stiffness_nm_rad[i] < 0.0)
            throw std::invalid_argument("joint '" + joint_names[i] + "' has no gains");
    }
}

}  // namespace stride::control
