#include "stride/hzd/yaw_steering.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "stride/math/dlqr.hpp"
#include "stride/math/rotations.hpp"
#include "stride/planning/steering.hpp"

namespace stride::hzd {

void eventSteeringTerm(const Eigen::VectorXd& beta, double theta_s, double theta_f, double theta,
                       Eigen::VectorXd& value, Eigen::VectorXd& d1, Eigen::VectorXd& d2) {
    const Eigen::Index n = beta.size();
    value.setZero(n);
    d1.setZero(n);
    d2.setZero(n);
    const double span = theta_f - theta_s;
    if (!(span > 0.0) || theta <= theta_s) return;  // eq. (45): u_s ≡ 0 for θ ≤ θ_s
    const double s = (theta - theta_s) / span;
    value = beta * (s * s * s);  // b0..b3 of eq. (44): the triple root at θ_s is the C² join
    d1 = beta * (3.0 * s * s / span);
    d2 = beta * (6.0 * s / (span * span));
}

SteeredZmpController::SteeredZmpController(const model::RobotModel& model, const BipedRoles& roles,
                                           const ReferenceGait& reference, double sole_height_m,
                                           const ZmpControllerParams& params)
    : model_(model),
      roles_(roles),
      ref_(reference),
      params_(params),
      zmp_model_(model, sole_height_m),
      ankle_(model, params.swing_ankle),
      joints_(params.partial_joint) {}

const ZmpController::Output& SteeredZmpController::step(const Input& input) {
    // The steps of ZmpController::step (eq. 24–31); the one difference is the joint rows'
    // reference h_j = h + u_s on the Q joints (u^d + u_s = C_u h_j since C_u picks Q, eq. 19).
    const ZmpController::Input& in = input.base;
    const int n = model_.numDofs();
    out_.status = ZmpControlStatus::kInvalidInput;
    out_.tau.setZero(n);
    out_.qdd.setZero(n);
    if (in.q.size() != n || in.qd.size() != n || !in.q.allFinite() || !in.qd.allFinite() ||
        (input.beta.size() != 0 && (input.beta.size() != 10 || !input.beta.allFinite()))) {
        return out_;
    }
    const StanceRoles& r = roles_.roles(in.stance);
    const double theta = r.theta_coeff.dot(in.q);
    const double theta_rate = r.theta_coeff.dot(in.qd);
    ref_.atTheta(theta, in.stance, roles_.legExchange(), sample_);
    out_.theta = theta;
    out_.theta_rate = theta_rate;
    out_.phase = sample_.s;
    out_.zmp_desired = sample_.zmp;
    hj_ = sample_.h;
    dhj_ = sample_.dh;
    ddhj_ = sample_.ddh;
    if (input.beta.size() == 10) {
        const double theta_s = 0.4 * ref_.thetaStart() + 0.6 * ref_.thetaEnd();  // θ_s = θ*
        eventSteeringTerm(input.beta, theta_s, ref_.thetaEnd(), theta, us_, us1_, us2_);
        for (int k = 0; k < 10; ++k) {
            const int j = r.Q[static_cast<size_t>(k)];
            hj_[j] += us_[k];
            dhj_[j] += us1_[k];
            ddhj_[j] += us2_[k];
        }
    }
    TrackingInput ai{&in.q, &in.qd,     &sample_.h, &sample_.dh, &sample_.ddh,
                     theta, theta_rate, &r,         nullptr};
    TrackingInput ji{&in.q, &in.qd, &hj_, &dhj_, &ddhj_, theta, theta_rate, &r, nullptr};
    const bool new_step = in.step_started || !have_stance_ || in.stance != last_stance_;
    have_stance_ = true;
    last_stance_ = in.stance;
    if (new_step) {
        uc_.clear(10);
        xic_.clear(2);
        if (params_.impact_modification_enabled) {  // eq. (27)
            Eigen::VectorXd y, yd;
            joints_.error(ji, y, yd);
            uc_.reset(y, yd, theta, theta_rate, ref_.thetaMid());
            ankle_.step(ai, ankle_out_);
            xic_.reset(ankle_out_.xi.head<2>(), ankle_out_.xi_rate.head<2>(), theta, theta_rate,
                       ref_.thetaMid());
        }
    }
    ai.modification = &xic_;
    ji.modification = &uc_;
    zmp_model_.affine(r.stance_foot_link, in.q, in.qd, in.gravity_m_s2, sample_.zmp, zmp_affine_);
    ankle_.step(ai, ankle_out_);
    joints_.step(ji, joint_out_);
    out_.xi = ankle_out_.xi;
    out_.y3 = joint_out_.y;
    A_.resize(n, n);
    B_.resize(n);
    A_.topRows(2) = zmp_affine_.W;
    A_.middleRows(2, 2) = ankle_out_.Ws;
    A_.bottomRows(10) = joint_out_.Wj;
    B_.head(2) = zmp_affine_.H;
    B_.segment(2, 2) = ankle_out_.Hs;
    B_.tail(10) = joint_out_.Hj;
    for (int i = 0; i < n; ++i) {  // row equilibration as in ZmpController
        const double s = A_.row(i).cwiseAbs().maxCoeff();
        if (s > 0.0) {
            A_.row(i) /= s;
            B_[i] /= s;
        }
    }
    lu_.compute(A_);
    out_.rcond = lu_.rcond();
    if (!(out_.rcond > params_.min_rcond)) {
        out_.status = ZmpControlStatus::kSingular;
        return out_;
    }
    out_.qdd = -lu_.solve(B_);  // eq. (31)
    const GroundWrench w =
        zmp_model_.wrench(r.stance_foot_link, in.q, in.qd, out_.qdd, in.gravity_m_s2, &out_.tau);
    out_.zmp = zmp_model_.zmp(w);
    out_.status = out_.tau.allFinite() ? ZmpControlStatus::kOk : ZmpControlStatus::kInvalidInput;
    if (out_.status != ZmpControlStatus::kOk) out_.tau.setZero(n);
    return out_;
}

namespace {

bool runSteered(SteeredZmpController& ctl, const HybridState& st, const Eigen::VectorXd& beta,
                Eigen::VectorXd& tau) {
    SteeredZmpController::Input in;
    in.base.q = st.q;
    in.base.qd = st.qd;
    in.base.stance = st.stance;
    in.base.step_started = st.step_started;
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
    const Eigen::MatrixXd CL = pj.outputMatrix(roles.roles(Stance::kLeft), n);
    const Eigen::MatrixXd CRE =
        pj.outputMatrix(roles.roles(Stance::kRight), n) * roles.legExchange();
    Eigen::Matrix<double, 10, 10> D = Eigen::Matrix<double, 10, 10>::Zero();
    for (int k = 0; k < 10; ++k) {
        D(k, k) = CRE(k, roles.roles(Stance::kLeft).Q[static_cast<size_t>(k)]) >= 0.0 ? 1.0 : -1.0;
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
        auto ctl = std::make_shared<SteeredZmpController>(model, roles, ref, sole_height_m, params);
        return HybridWalker::Controller([ctl, beta](const HybridState& st, Eigen::VectorXd& tau) {
            // β acts in the map's left stance step only (the next step is nominal).
            return runSteered(*ctl, st, st.stance == Stance::kLeft ? beta : Eigen::VectorXd(), tau);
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
    const int q2 = roles_.roles(Stance::kLeft).q2;
    const double sigma = rec.stance == Stance::kLeft ? 1.0 : -1.0;
    Eigen::Vector4d dxe;
    dxe.head<3>() << rec.q_section[q2], rec.qd_section[q2], rec.theta_rate_section;
    dxe.head<3>() -= design_.x_star;  // the record is mirrored to left-stance coordinates
    // eq. (50) in this stance's mirrored frame, then the saturation of eq. (51).
    const double err = sigma * math::wrapAngle(sectionWalkingDirection(rec) - c_rad_);
    last_dq0_ = err - design_.w_star;
    dxe[3] = planning::saturateDirectionError(last_dq0_, steering_.q_sat_rad);
    const Eigen::VectorXd beta_left = -design_.K * dxe;  // eq. (52)
    beta_ = rec.stance == Stance::kLeft ? beta_left : Eigen::VectorXd(design_.mirror * beta_left);
    beta_stance_ = rec.stance;
}

HybridWalker::Controller YawSteering::controller() {
    return [this](const HybridState& st, Eigen::VectorXd& tau) {
        // β is set at this step's section; before it (and in the next step) u_s is zero.
        return runSteered(ctl_, st, st.stance == beta_stance_ ? beta_ : Eigen::VectorXd(), tau);
    };
}

}  // namespace stride::hzd
