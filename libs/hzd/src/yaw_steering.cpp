#include "stride/hzd/yaw_steering.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "stride/math/dlqr.hpp"
#include "stride/math/rotations.hpp"
#include "stride/planning/steering.hpp"

namespace stride::hzd {

namespace {

bool runSteered(ZmpController& ctl, const HybridState& st, const Eigen::VectorXd& beta,
                Eigen::VectorXd& tau) {
    ZmpController::Input in;
    in.q = st.q;
    in.qd = st.qd;
    in.stance = st.stance;
    in.step_started = st.step_started;
    in.beta = beta;
    const ZmpController::Output& out = ctl.step(in);
    tau = out.tau;
    return out.status == ZmpControlStatus::kOk;
}

// D_u with C_R E = D_u C_L: how the right stance's outputs mirror the left's (±1 each).
Eigen::Matrix<double, 10, 10> outputMirror(const BipedRoles& roles,
                                           const PartialJointParams& params) {
    const PartialJointController pj(params);
    const int n = roles.numDofs();
    const Eigen::MatrixXd CL = pj.outputMatrix(roles.roles(common::Side::kLeft), n);
    const Eigen::MatrixXd CRE =
        pj.outputMatrix(roles.roles(common::Side::kRight), n) * roles.legExchange();
    Eigen::Matrix<double, 10, 10> D = Eigen::Matrix<double, 10, 10>::Zero();
    for (int k = 0; k < 10; ++k) {
        D(k, k) =
            CRE(k, roles.roles(common::Side::kLeft).Q[static_cast<size_t>(k)]) >= 0.0 ? 1.0 : -1.0;
    }
    if ((CRE - D * CL).cwiseAbs().maxCoeff() > 1e-12) {
        throw std::invalid_argument(
            "yaw steering: this M1 breaks the leg symmetry (it mixes q2 into an output whose joint "
            "does not change sign with the mirror); the per-stage law needs C_R E = D C_L");
    }
    return D;
}

}  // namespace

PoincareMap::ClosedLoop steeredClosedLoop(const model::RobotModel& model, const BipedRoles& roles,
                                          const ReferenceGait& ref, double sole_height_m,
                                          const ZmpControllerParams& params) {
    return [&model, &roles, &ref, sole_height_m, params](const Eigen::VectorXd& beta) {
        auto ctl = std::make_shared<ZmpController>(model, roles, ref, sole_height_m, params);
        return HybridWalker::Controller([ctl, beta](const HybridState& st, Eigen::VectorXd& tau) {
            // β acts in the map's left stance step only (the next step is nominal).
            return runSteered(*ctl, st, st.stance == common::Side::kLeft ? beta : Eigen::VectorXd(),
                              tau);
        });
    };
}

YawSteeringDesign designYawSteering(const PoincareMap& map, const Eigen::Vector3d& x_star,
                                    const YawSteeringParams& params) {
    YawSteeringDesign d;
    d.x_star = x_star;
    PoincareStatus failure = PoincareStatus::kOk;
    // f(x, β) = [x_{k+1}; q0_{k+1} − q0_k] of one left stance step (start stance foot along x).
    const auto f = [&](const Eigen::Vector3d& x,
                       const Eigen::VectorXd& beta) -> std::optional<Eigen::VectorXd> {
        const PoincareStep s = map.step(x, beta);
        if (s.status != PoincareStatus::kOk) {
            failure = s.status;
            return std::nullopt;
        }
        Eigen::Vector4d v;
        v << s.x_next, s.q0_next - s.q0_start;
        return Eigen::VectorXd(v);
    };
    const PoincareStep s0 = map.step(x_star);
    if (s0.status != PoincareStatus::kOk) {
        d.status = s0.status;
        return d;
    }
    d.w_star = s0.q0_start;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(10);
    const auto Jx =
        centralDifferenceJacobian([&](const Eigen::VectorXd& x) { return f(x, zero); }, x_star,
                                  Eigen::Vector3d::Constant(map.params().jacobian_step));
    const auto Jb =
        centralDifferenceJacobian([&](const Eigen::VectorXd& b) { return f(x_star, b); }, zero,
                                  Eigen::VectorXd::Constant(10, params.beta_step));
    if (!Jx || !Jb) {
        d.status = failure;
        return d;
    }
    d.Ae.topLeftCorner<4, 3>() = *Jx;  // [A^z; ∂q0/∂x] (eq. 41)
    d.Ae.topRightCorner<3, 1>().setZero();
    d.Ae(3, 3) = 1.0;  // eq. (42): a heading perturbation is conserved
    d.F = *Jb;
    const Eigen::Matrix4d D = Eigen::Vector4d(1, 1, 1, -1).asDiagonal();
    const Eigen::Matrix4d Q = Eigen::Matrix4d::Identity();
    const Eigen::MatrixXd R = params.r * Eigen::MatrixXd::Identity(10, 10);
    const math::DareSolution local = math::solveDare(D * d.Ae, D * d.F, Q, R);
    d.K = local.K;
    d.eig_closed = local.closed_loop_poles;
    const math::DareSolution paper = math::solveDare(d.Ae, d.F, Q, R);
    d.K_paper = paper.K;
    d.eig_paper = paper.closed_loop_poles;
    d.eig_Ae = Eigen::EigenSolver<Eigen::MatrixXd>(d.Ae, false).eigenvalues();
    d.status = PoincareStatus::kOk;
    return d;
}

YawSteering::YawSteering(const model::RobotModel& model, const BipedRoles& roles,
                         const ReferenceGait& ref, double sole_height_m,
                         const ZmpControllerParams& params, const YawSteeringDesign& design,
                         const YawSteeringParams& steering)
    : roles_(roles),
      design_(design),
      steering_(steering),
      ctl_(model, roles, ref, sole_height_m, params) {
    design_.mirror = outputMirror(roles, params.partial_joint);
}

void YawSteering::onSection(const HybridStepRecord& rec) {
    const int q2 = roles_.roles(common::Side::kLeft).q2;
    const double sigma = rec.stance == common::Side::kLeft ? 1.0 : -1.0;
    Eigen::Vector4d dxe;
    dxe.head<3>() << rec.q_section[q2], rec.qd_section[q2], rec.theta_rate_section;
    dxe.head<3>() -= design_.x_star;  // the record is mirrored to left-stance coordinates
    // eq. (50) in this stance's mirrored frame, then the saturation of eq. (51).
    const double err = sigma * math::wrapAngle(sectionWalkingDirection(rec) - c_rad_);
    last_dq0_ = err - design_.w_star;
    dxe[3] = planning::saturateDirectionError(last_dq0_, steering_.q_sat_rad);
    const Eigen::VectorXd beta_left = -design_.K * dxe;  // eq. (52)
    beta_ =
        rec.stance == common::Side::kLeft ? beta_left : Eigen::VectorXd(design_.mirror * beta_left);
    beta_stance_ = rec.stance;
}

HybridWalker::Controller YawSteering::controller() {
    return [this](const HybridState& st, Eigen::VectorXd& tau) {
        // β is set at this step's section; before it (and in the next step) u_s is zero.
        return runSteered(ctl_, st, st.stance == beta_stance_ ? beta_ : Eigen::VectorXd(), tau);
    };
}

}  // namespace stride::hzd
