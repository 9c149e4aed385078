// Impact model of the steering paper §2.2.3, eq. (7): at touchdown of the flat swing foot the
// configuration is unchanged and the joint velocities jump linearly, q̇⁺ = I(q⁻) q̇⁻ (here in the
// model's joint coordinates; the paper's E of eq. 7 relabels the legs and is applied by the caller
// as BipedRoles::legExchange()).
//
// Rigid, inelastic impact of the whole swing sole, the old stance foot leaving the ground: the
// impulse acts only on the new stance foot, so the generalised momentum is conserved along every
// motion that keeps that foot fixed. Those motions are the joint velocities of the model rooted at
// the new stance foot, hence M_new(q) q̇⁺ = K(q) q̇⁻ with the kinetic-energy inner products
// M_new = Σ_l J_l,newᵀ D_l J_l,new, K = Σ_l J_l,newᵀ D_l J_l,old, D_l = diag(m_l 1, I_l) at the
// link CoM, and J_l,old / J_l,new the link Jacobians of the old / new rooted models expressed in
// one frame.
#pragma once

#include <Eigen/Core>

#include "stride/model/robot_model.hpp"

namespace stride::hzd {

struct ImpactResult {
    Eigen::MatrixXd I;  ///< q̇⁺ = I q̇⁻
    Eigen::VectorXd qd_plus;
    /// Impulse of the ground on the new stance foot (N s), in the old stance foot frame.
    Eigen::Vector3d impulse_ns = Eigen::Vector3d::Zero();
    /// Velocity of the old stance foot's origin just after the impact (m/s), old stance frame:
    /// z ≥ 0 for the old foot to leave the ground as the model assumes.
    Eigen::Vector3d old_foot_velocity_m_s = Eigen::Vector3d::Zero();
};

class ImpactMap {
  public:
    explicit ImpactMap(const model::RobotModel& model) : model_(model) {}
    /// Old stance foot `old_stance_link` on the ground before, `new_stance_link` landing.
    void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd_minus, int old_stance_link,
                 int new_stance_link, ImpactResult& out) const;
    /// M_new computed the same way (equals massMatrix(new_stance_link, q); for tests).
    Eigen::MatrixXd kineticMatrix(const Eigen::VectorXd& q, int root, int frame) const;

  private:
    const model::RobotModel& model_;
};

}  // namespace stride::hzd
