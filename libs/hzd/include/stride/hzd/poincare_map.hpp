// The restricted Poincaré map of the steering paper §5 on the rigid flat-foot model.
//
// Section S_θ: θ = θ* = 0.4 θ_i + 0.6 θ_f (§5.1), past mid-step, so u_c = ξ_xyc = 0 there. On
// S_θ ∩ Z (Z: all outputs of eq. 25 and their rates zero) the state is fixed by
// x = [q2, q̇2, θ̇] (left-stance coordinates):
//   Q = u^d(θ*) − M1 q2                    (eq. 32; u^d = C_u h^d, C_u of eq. 19–20)
//   q12, q13 from ξ_xy(q) = 0              (eq. 33; Newton on the swing foot orientation)
//   q3 from θ = q3 + q4/2 = θ*              (eq. 8, 34, with the URDF signs of BipedRoles)
//   q̇ from the rates: Q̇ = ∂u^d/∂θ θ̇ − M1 q̇2, ξ̇_xy = 0, θ̇ = c_θ·q̇      (eq. 35)
// P^z(x; M1) integrates the closed loop (the ZMP law of eq. 30–31, which keeps the state on Z, so
// the HZD of eq. 36 is what evolves) on HybridWalker from this state through the impact (eq. 7,
// u_c re-fitted) to the next section, and reads x there (mirrored by E for the right stance).
// A start that does not complete the step (no touchdown, controller failure, contact lost)
// returns a status, not a number.
//
// x* by Newton on P^z(x) − x from the reference's own x (the reference is periodic, §5.2, so x*
// is near it; the residual is the integration and event error of the rigid model). A^z (eq. 37)
// by central differences.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <vector>

#include "stride/hzd/hybrid_walker.hpp"
#include "stride/hzd/zmp_controller.hpp"

namespace stride::hzd {

enum class PoincareStatus {
    kOk = 0,
    kInvalidStart,      ///< no state on S_θ ∩ Z for this x (eq. 33 has no solution nearby)
    kControllerFailed,  ///< the law gave no torque (A of eq. 30 singular or a bad state)
    kNoTouchdown,       ///< the step did not end within max_step_duration_s (fallen)
    kNoSection,         ///< the next step did not reach θ* (fell back)
    kContactLost,       ///< ZMP left the sole or F_z ≤ 0: the flat-foot model is invalid
    kNoConvergence,     ///< Newton on P^z(x) − x did not converge
};
const char* toString(PoincareStatus s);

struct PoincareMapParams {
    HybridWalkerParams walker = [] {
        HybridWalkerParams p;
        p.control_period_s = 0.001;
        p.control_per_stage = true;  // the continuous-time law whose HZD §5 analyses
        return p;
    }();
    /// A step whose ZMP margin drops below this counts as contact lost (m; 0: the sole's edge).
    double min_zmp_margin_m = 0.0;
    double min_normal_force_n = 0.0;  ///< likewise for the normal force (N)
    double newton_tolerance = 1e-9;   ///< ‖P^z(x) − x‖ for the fixed point (rad, rad/s)
    int newton_max_iterations = 8;
    double jacobian_step = 1e-4;  ///< central-difference step on every component of x (rad, rad/s)

    template <class V>
    void describe(V& v) {
        v.section("walker", walker);
        v.param("min_zmp_margin_m", min_zmp_margin_m, {-0.1, 0.1}, "m",
                "ZMP margin below which a step counts as contact lost");
        v.param("min_normal_force_n", min_normal_force_n, {-1e3, 1e4}, "N",
                "normal force below which a step counts as contact lost");
        v.param("newton_tolerance", newton_tolerance, {1e-14, 1e-3}, "rad, rad/s",
                "fixed-point residual |P(x) - x|");
        v.param("newton_max_iterations", newton_max_iterations, {1, 50}, "",
                "Newton iterations for the fixed point");
        v.param("jacobian_step", jacobian_step, {1e-9, 1e-1}, "rad, rad/s",
                "central-difference step for A^z (see the step-size study in the README)");
    }
};

/// One evaluation of the map.
struct PoincareStep {
    PoincareStatus status = PoincareStatus::kInvalidStart;
    Eigen::Vector3d x_next = Eigen::Vector3d::Zero();
    /// Walking direction q0 = (q_l + q_r)/2 (eq. 39) at the start and at the next section (rad,
    /// world; the start stance foot along x).
    double q0_start = 0.0, q0_next = 0.0;
    std::vector<HybridStepRecord> records;
};

/// A^z and what it says about stability.
struct PoincareJacobian {
    PoincareStatus status = PoincareStatus::kInvalidStart;
    Eigen::MatrixXd A;  ///< ∂P/∂x (rows: outputs)
    Eigen::VectorXcd eigenvalues;
    double max_abs_eigenvalue = 0.0;
};

struct PoincareFixedPoint {
    PoincareStatus status = PoincareStatus::kNoConvergence;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double residual = 0.0;  ///< ‖P^z(x) − x‖
    int iterations = 0;
    PoincareJacobian jacobian;  ///< A^z at x (from the last Newton step's differences)
};

/// A map R^n → R^m that can fail (nullopt).
using VectorMap = std::function<std::optional<Eigen::VectorXd>(const Eigen::VectorXd&)>;

/// Central differences (f(x + h e_i) − f(x − h e_i)) / 2h column by column; step h_i per
/// component. Nullopt when any evaluation fails.
std::optional<Eigen::MatrixXd> centralDifferenceJacobian(const VectorMap& f,
                                                         const Eigen::VectorXd& x,
                                                         const Eigen::VectorXd& step);

/// Eigenvalues and their largest magnitude.
void eigenSummary(const Eigen::MatrixXd& A, Eigen::VectorXcd& eigenvalues, double& max_abs);

class PoincareMap {
  public:
    /// The closed loop the map runs: a fresh controller for one evaluation, with the per-step
    /// input β (empty for the plain map; the event-based term of §7.2 otherwise) and the record
    /// of the step in progress's section (for event-based laws; may be ignored).
    using ClosedLoop = std::function<HybridWalker::Controller(const Eigen::VectorXd& beta)>;

    /// The plain map P^z(x; M1): the proposed law with `controller` params (M1 inside).
    PoincareMap(const model::RobotModel& model, const BipedRoles& roles,
                const ReferenceGait& reference, const SoleGeometry& sole,
                const ZmpControllerParams& controller, const PoincareMapParams& params);
    /// Any closed loop, for the extended map with β (yaw steering). The state on Z still uses
    /// `controller`'s M1 (eq. 32).
    PoincareMap(const model::RobotModel& model, const BipedRoles& roles,
                const ReferenceGait& reference, const SoleGeometry& sole,
                const ZmpControllerParams& controller, const PoincareMapParams& params,
                ClosedLoop closed_loop);

    double thetaSection() const { return walker_.thetaSection(); }
    /// x of the reference at θ*: [q2^d(θ*), ∂q2^d/∂θ θ̇*, θ̇*] (§5.2).
    Eigen::Vector3d referencePoint() const;
    /// Eq. (32)–(35): the full state on S_θ ∩ Z (left stance) for x. False if eq. (33) fails.
    bool stateOnZ(const Eigen::Vector3d& x, Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
    /// P^z(x) (and the walking direction across the step), optional β for the closed loop.
    PoincareStep step(const Eigen::Vector3d& x, const Eigen::VectorXd& beta = {}) const;
    /// A^z at x with the central-difference step h on every component.
    PoincareJacobian jacobian(const Eigen::Vector3d& x, double h) const;
    /// Newton on P^z(x) − x from x0.
    PoincareFixedPoint fixedPoint(const Eigen::Vector3d& x0) const;

    const HybridWalker& walker() const { return walker_; }
    const BipedRoles& roles() const { return roles_; }
    const ReferenceGait& reference() const { return ref_; }
    const PoincareMapParams& params() const { return params_; }

  private:
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    const ReferenceGait& ref_;
    SoleGeometry sole_;
    ZmpControllerParams ctl_params_;
    PoincareMapParams params_;
    HybridWalker walker_;
    ClosedLoop closed_loop_;
};

/// The walker's controller for the proposed law (eq. 30–31): `ctl` must outlive it.
HybridWalker::Controller zmpLawController(ZmpController& ctl);

/// q0 (eq. 39, planning::walkingDirection) at a record's section, from the feet's world poses.
double sectionWalkingDirection(const HybridStepRecord& record);

}  // namespace stride::hzd
