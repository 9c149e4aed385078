#include "stride/hzd/impact_map.hpp"

#include <Eigen/Cholesky>

#include <vector>

namespace stride::hzd {
namespace {

// Link Jacobian (CoM linear velocity; angular velocity) of the model rooted at `root`, expressed in
// the frame of link `frame`.
Eigen::MatrixXd linkJacobian(const model::RobotModel& m, const Eigen::VectorXd& q, int link,
                             int root, const Eigen::Matrix3d& R_frame_root) {
    Eigen::MatrixXd J = m.frameJacobian(q, link, root, m.link(link).com_m);
    J.topRows(3) = R_frame_root * J.topRows(3);
    J.bottomRows(3) = R_frame_root * J.bottomRows(3);
    return J;
}

}  // namespace

Eigen::MatrixXd ImpactMap::kineticMatrix(const Eigen::VectorXd& q, int root, int frame) const {
    const int n = model_.numDofs();
    const auto poses = model_.forwardKinematics(q, frame);
    const Eigen::Matrix3d R_fr = poses[static_cast<size_t>(root)].linear();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
    for (int l = 0; l < model_.numLinks(); ++l) {
        const model::LinkInfo& li = model_.link(l);
        if (li.mass_kg <= 0.0) continue;
        const Eigen::MatrixXd J = linkJacobian(model_, q, l, root, R_fr);
        const Eigen::Matrix3d R = poses[static_cast<size_t>(l)].linear();
        const Eigen::Matrix3d Iw = R * li.inertia_com_kgm2 * R.transpose();
        M += li.mass_kg * J.topRows(3).transpose() * J.topRows(3) +
             J.bottomRows(3).transpose() * Iw * J.bottomRows(3);
    }
    return M;
}

void ImpactMap::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd_minus, int old_link,
                        int new_link, ImpactResult& out) const {
    const int n = model_.numDofs();
    // Everything in the old stance frame (fixed on the ground before the impact).
    const auto poses = model_.forwardKinematics(q, old_link);
    const Eigen::Matrix3d R_on = poses[static_cast<size_t>(new_link)].linear();
    const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
    Eigen::MatrixXd Mn = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n);
    Eigen::Vector3d p_minus = Eigen::Vector3d::Zero();
    std::vector<Eigen::MatrixXd> Jn(static_cast<size_t>(model_.numLinks()));
    for (int l = 0; l < model_.numLinks(); ++l) {
        const model::LinkInfo& li = model_.link(l);
        if (li.mass_kg <= 0.0) continue;
        const Eigen::MatrixXd Jo = linkJacobian(model_, q, l, old_link, I3);
        Jn[static_cast<size_t>(l)] = linkJacobian(model_, q, l, new_link, R_on);
        const Eigen::MatrixXd& J = Jn[static_cast<size_t>(l)];
        const Eigen::Matrix3d R = poses[static_cast<size_t>(l)].linear();
        const Eigen::Matrix3d Iw = R * li.inertia_com_kgm2 * R.transpose();
        Mn += li.mass_kg * J.topRows(3).transpose() * J.topRows(3) +
              J.bottomRows(3).transpose() * Iw * J.bottomRows(3);
        K += li.mass_kg * J.topRows(3).transpose() * Jo.topRows(3) +
             J.bottomRows(3).transpose() * Iw * Jo.bottomRows(3);
        p_minus += li.mass_kg * Jo.topRows(3) * qd_minus;
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(Mn);
    out.I = ldlt.solve(K);
    out.qd_plus = out.I * qd_minus;
    Eigen::Vector3d p_plus = Eigen::Vector3d::Zero();
    for (int l = 0; l < model_.numLinks(); ++l) {
        const model::LinkInfo& li = model_.link(l);
        if (li.mass_kg <= 0.0) continue;
        p_plus += li.mass_kg * Jn[static_cast<size_t>(l)].topRows(3) * out.qd_plus;
    }
    out.impulse_ns = p_plus - p_minus;  // only the new foot is pushed by the ground
    out.old_foot_velocity_m_s =
        R_on * (model_.frameJacobian(q, old_link, new_link).topRows(3) * out.qd_plus);
}

}  // namespace stride::hzd
