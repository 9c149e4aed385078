// ZMP dynamics of the single support phase, steering paper §2.2.1–2.2.2, eq. (1)–(6): the ground
// wrench (F, M) on the stance foot from Newton–Euler (libs/model, the stance foot as fixed root),
// the horizontal moment about a sole point P, M_p = M − OP × F (eq. 2), and its affine form in the
// joint accelerations [M_px, M_py] = W q̈ + H (eq. 3) with H and W by eq. (4), (5).
#pragma once

#include <Eigen/Core>

#include "stride/model/robot_model.hpp"

namespace stride::hzd {

struct GroundWrench {
    Eigen::Vector3d force_n = Eigen::Vector3d::Zero();    ///< F, stance foot frame
    Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();  ///< M about the foot frame origin O
};

/// W (2 x n) and H (2) of eq. (3): [M_px, M_py] = W q̈ + H.
struct ZmpAffine {
    Eigen::MatrixXd W;
    Eigen::Vector2d H = Eigen::Vector2d::Zero();
};

class ZmpModel {
  public:
    /// `sole_height_m`: the sole plane is z = -sole_height_m in the stance foot link frame (the
    /// ZMP lies in it). Keeps a reference to `model`.
    ZmpModel(const model::RobotModel& model, double sole_height_m);

    /// Eq. (1): F, M (and the joint torques Γ into `tau` when not null) at (q, q̇, q̈), stance
    /// foot `stance_link` fixed, gravity given in its frame.
    GroundWrench wrench(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_m_s2,
                        Eigen::VectorXd* tau = nullptr) const;
    /// Eq. (2): horizontal components of M_p = M − OP × F, P = (p_x, p_y) on the sole plane.
    Eigen::Vector2d horizontalMoment(const GroundWrench& w, const Eigen::Vector2d& p) const;
    /// The ZMP (eq. 6: the sole point where M_px = M_py = 0), stance foot frame x, y. NaN when
    /// F_z ≤ 0 (no ZMP: the foot is not pressed on the ground).
    Eigen::Vector2d zmp(const GroundWrench& w) const;
    /// Eq. (4), (5) with P = p: H = f(q, q̇, 0), W(:, i) = f(q, q̇, e_i) − H. f is affine in q̈, so
    /// the unit differences are exact (n + 1 Newton–Euler passes).
    void affine(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                const Eigen::Vector3d& gravity_m_s2, const Eigen::Vector2d& p,
                ZmpAffine& out) const;

    double soleHeight() const { return sole_height_m_; }
    const model::RobotModel& model() const { return model_; }

  private:
    const model::RobotModel& model_;
    double sole_height_m_;
    mutable Eigen::VectorXd tau_, qdd_;
};

}  // namespace stride::hzd
