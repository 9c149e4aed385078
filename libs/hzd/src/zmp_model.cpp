#include "stride/hzd/zmp_model.hpp"

#include <limits>

namespace stride::hzd {

ZmpModel::ZmpModel(const model::RobotModel& model, double sole_height_m)
    : model_(model), sole_height_m_(sole_height_m) {}

GroundWrench ZmpModel::wrench(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_m_s2,
                              Eigen::VectorXd* tau) const {
    GroundWrench w;
    model_.inverseDynamics(stance_link, q, qd, qdd, gravity_m_s2, tau ? *tau : tau_, w.force_n,
                           w.moment_nm);
    return w;
}

Eigen::Vector2d ZmpModel::horizontalMoment(const GroundWrench& w, const Eigen::Vector2d& p) const {
    const Eigen::Vector3d op(p.x(), p.y(), -sole_height_m_);
    const Eigen::Vector3d mp = w.moment_nm - op.cross(w.force_n);  // eq. (2)
    return mp.head<2>();
}

Eigen::Vector2d ZmpModel::zmp(const GroundWrench& w) const {
    const Eigen::Vector3d& f = w.force_n;
    const Eigen::Vector3d& m = w.moment_nm;
    if (!(f.z() > 0.0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    // M_px = M_x − (p_y F_z − p_z F_y) = 0 and M_py = M_y − (p_z F_x − p_x F_z) = 0, p_z = −h.
    const double pz = -sole_height_m_;
    return {(pz * f.x() - m.y()) / f.z(), (m.x() + pz * f.y()) / f.z()};
}

void ZmpModel::affine(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::Vector3d& gravity_m_s2, const Eigen::Vector2d& p,
                      ZmpAffine& out) const {
    const int n = model_.numDofs();
    qdd_.setZero(n);
    out.H = horizontalMoment(wrench(stance_link, q, qd, qdd_, gravity_m_s2), p);  // eq. (4)
    out.W.resize(2, n);
    for (int i = 0; i < n; ++i) {
        qdd_[i] = 1.0;
        out.W.col(i) = horizontalMoment(wrench(stance_link, q, qd, qdd_, gravity_m_s2), p) - out.H;
        qdd_[i] = 0.0;  // eq. (5)
    }
}

}  // namespace stride::hzd
