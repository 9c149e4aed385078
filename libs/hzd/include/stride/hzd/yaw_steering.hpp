// Event-based yaw steering of the steering paper §7 on the rigid model.
//
// The walking direction q0 = (q_l + q_r)/2 (eq. 39) is conserved by the dynamics (they are
// invariant under a rotation about z), so the extended map of x^e = [x, q0] has an eigenvalue 1
// (eq. 40–42). The event-based term u_s (eq. 43–45) adds β ((θ − θ_s)/(θ_f − θ_s))³ to the
// partial-joint reference from θ_s = θ* on (zero and C² at θ_s, β at θ_f), β ∈ R^10 set once
// per step at the Poincaré section from δβ = −K δx^e (eq. 47, 52); F = ∂P/∂β numerically, K by
// DLQR with r = 5 (eq. 46–47), δq0 saturated at Q_sat (eq. 51; 5° here, see the param).
//
// The leg symmetry (§7.3.1, "the corresponding states of the other leg"): the map is the left
// stance step; a right stance step is its mirror image (BipedRoles::legExchange, y → −y), so at a
// right-stance section the mirrored state and the mirrored heading w = −(q0 − C) enter the law,
// and β is mirrored back into the right stance's outputs. In these per-stance (mirrored)
// coordinates the heading's row of eq. (42) changes sign (w_{k+1} = −w_k − ...: eigenvalue −1,
// the same marginal mode as the paper's 1 in world coordinates, where q0* alternates with the
// stance). The gain is designed on that per-step map, A_loc = D A^e, F_loc = D F with
// D = diag(1, 1, 1, −1), so that eig(A_loc − F_loc K) is the closed loop actually run; the
// paper's eig(A^e − F K) for K = dlqr(A^e, F) is reported alongside (eq. 48).
#pragma once

#include <Eigen/Core>

#include "stride/hzd/poincare_map.hpp"
#include "stride/hzd/zmp_controller.hpp"

namespace stride::hzd {

struct YawSteeringParams {
    double r = 5.0;  ///< input weight of the DLQR cost (eq. 47 text)
    /// Q_sat of eq. (51). The paper's 9° loses the flat-foot contact on the adult robot's rigid
    /// model with r = 5 (ZMP out of the sole at 7°, a fall at 9°, turning 25° from rest: the test
    /// YawSteering.TurnsToANewDirection*, STRIDE_HZD_QSAT_DEG by hand); 5° turns it cleanly.
    double q_sat_rad = 5.0 * M_PI / 180.0;
    double beta_step = 1e-4;  ///< central-difference step for F (rad)

    template <class V>
    void describe(V& v) {
        v.param("r", r, {1e-6, 1e6}, "", "DLQR weight on beta (cost sum dx'dx + r dbeta'dbeta)");
        v.param("q_sat_rad", q_sat_rad, {0.0, 3.2}, "rad", "saturation of the heading error");
        v.param("beta_step", beta_step, {1e-8, 1e-1}, "rad", "difference step for F = dP/dbeta");
    }
};

/// The linear design of §7.1–7.2 at the fixed point.
struct YawSteeringDesign {
    PoincareStatus status = PoincareStatus::kInvalidStart;
    Eigen::Vector3d x_star = Eigen::Vector3d::Zero();
    double w_star = 0.0;  ///< the per-stance heading at the section on the orbit (left stance, rad)
    Eigen::Matrix4d Ae = Eigen::Matrix4d::Zero();    ///< eq. (42), world heading
    Eigen::MatrixXd F;                               ///< 4 × 10, eq. (46)
    Eigen::MatrixXd K;                               ///< 10 × 4, on the per-stance map
    Eigen::MatrixXd K_paper;                         ///< 10 × 4, dlqr(A^e, F)
    Eigen::VectorXcd eig_Ae, eig_closed, eig_paper;  ///< eig A^e, A_loc − F_loc K, A^e − F K_p
    Eigen::Matrix<double, 10, 10> mirror = Eigen::Matrix<double, 10, 10>::Identity();  ///< D_u
};

/// Designs K on `map` (whose closed loop must take β, e.g. steeredClosedLoop) at x*.
YawSteeringDesign designYawSteering(const PoincareMap& map, const Eigen::Vector3d& x_star,
                                    const YawSteeringParams& params);

/// The closed loop for PoincareMap with β: ZmpController with u_s (Input::beta), β for the left
/// stance.
PoincareMap::ClosedLoop steeredClosedLoop(const model::RobotModel& model, const BipedRoles& roles,
                                          const ReferenceGait& ref, double sole_height_m,
                                          const ZmpControllerParams& params);

/// The per-step law of eq. (50)–(52) with the leg symmetry, for a HybridWalker run: call
/// onSection at each section event; controller() runs the steered law with the current β.
class YawSteering {
  public:
    YawSteering(const model::RobotModel& model, const BipedRoles& roles, const ReferenceGait& ref,
                double sole_height_m, const ZmpControllerParams& params,
                const YawSteeringDesign& design, const YawSteeringParams& steering);
    /// C_k of eq. (49)–(55): the desired direction offset (rad, world).
    void setTarget(double c_rad) { c_rad_ = c_rad; }
    void onSection(const HybridStepRecord& rec);
    HybridWalker::Controller controller();
    const Eigen::VectorXd& beta() const { return beta_; }  ///< in the present stance's outputs
    double lastHeadingError() const { return last_dq0_; }

  private:
    const BipedRoles& roles_;
    YawSteeringDesign design_;
    YawSteeringParams steering_;
    ZmpController ctl_;
    double c_rad_ = 0.0, last_dq0_ = 0.0;
    Eigen::VectorXd beta_ = Eigen::VectorXd::Zero(10);
    common::Side beta_stance_ = common::Side::kLeft;
};

}  // namespace stride::hzd
