#include "stride/hzd/poincare_map.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <memory>

#include "stride/hzd/partial_joint.hpp"
#include "stride/hzd/swing_ankle.hpp"
#include "stride/planning/steering.hpp"

namespace stride::hzd {

namespace {

// The plain closed loop: the proposed law (eq. 30–31) on the model, β unused.
PoincareMap::ClosedLoop proposedLaw(const model::RobotModel& model, const BipedRoles& roles,
                                    const ReferenceGait& ref, double sole_height_m,
                                    const ZmpControllerParams& params) {
    return [&model, &roles, &ref, sole_height_m, params](const Eigen::VectorXd&) {
        auto ctl = std::make_shared<ZmpController>(model, roles, ref, sole_height_m, params);
        return HybridWalker::Controller(
            [ctl, law = zmpLawController(*ctl)](const HybridState& st, Eigen::VectorXd& tau) {
                return law(st, tau);
            });
    };
}

}  // namespace

const char* toString(PoincareStatus s) {
    switch (s) {
        case PoincareStatus::kOk:
            return "ok";
        case PoincareStatus::kInvalidStart:
            return "invalid start";
        case PoincareStatus::kControllerFailed:
            return "controller failed";
        case PoincareStatus::kNoTouchdown:
            return "no touchdown";
        case PoincareStatus::kNoSection:
            return "no section";
        case PoincareStatus::kContactLost:
            return "contact lost";
        case PoincareStatus::kNoConvergence:
            return "no convergence";
    }
    return "?";
}

HybridWalker::Controller zmpLawController(ZmpController& ctl) {
    return [&ctl](const HybridState& st, Eigen::VectorXd& tau) {
        ZmpController::Input in;
        in.q = st.q;
        in.qd = st.qd;
        in.stance = st.stance;
        in.step_started = st.step_started;
        const ZmpController::Output& out = ctl.step(in);
        tau = out.tau;
        return out.status == ZmpControlStatus::kOk;
    };
}

double sectionWalkingDirection(const HybridStepRecord& r) {
    const double stance = yawOf(r.stance_foot_world), swing = yawOf(r.swing_foot_world_section);
    return r.stance == common::Side::kLeft ? planning::walkingDirection(stance, swing)
                                           : planning::walkingDirection(swing, stance);
}

std::optional<Eigen::MatrixXd> centralDifferenceJacobian(const VectorMap& f,
                                                         const Eigen::VectorXd& x,
                                                         const Eigen::VectorXd& step) {
    Eigen::MatrixXd J;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        Eigen::VectorXd xp = x, xm = x;
        xp[i] += step[i];
        xm[i] -= step[i];
        const auto fp = f(xp);
        const auto fm = f(xm);
        if (!fp || !fm || fp->size() != fm->size()) return std::nullopt;
        if (i == 0) J.resize(fp->size(), x.size());
        J.col(i) = (*fp - *fm) / (2.0 * step[i]);
    }
    return J;
}

void eigenSummary(const Eigen::MatrixXd& A, Eigen::VectorXcd& ev, double& max_abs) {
    ev = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    max_abs = 0.0;
    for (Eigen::Index i = 0; i < ev.size(); ++i) max_abs = std::max(max_abs, std::abs(ev[i]));
}

PoincareMap::PoincareMap(const model::RobotModel& model, const BipedRoles& roles,
                         const ReferenceGait& reference, const SoleGeometry& sole,
                         const ZmpControllerParams& controller, const PoincareMapParams& params)
    : PoincareMap(model, roles, reference, sole, controller, params,
                  proposedLaw(model, roles, reference, sole.height_m, controller)) {}

PoincareMap::PoincareMap(const model::RobotModel& model, const BipedRoles& roles,
                         const ReferenceGait& reference, const SoleGeometry& sole,
                         const ZmpControllerParams& controller, const PoincareMapParams& params,
                         ClosedLoop closed_loop)
    : model_(model),
      roles_(roles),
      ref_(reference),
      sole_(sole),
      ctl_params_(controller),
      params_(params),
      walker_(model, roles, reference, sole, params.walker),
      closed_loop_(std::move(closed_loop)) {}

Eigen::Vector3d PoincareMap::referencePoint() const {
    ReferenceSample s;
    ref_.atTheta(thetaSection(), common::Side::kLeft, roles_.legExchange(), s);
    const int q2 = roles_.roles(common::Side::kLeft).q2;
    return {s.h[q2], s.dh[q2] * s.theta_rate_nom, s.theta_rate_nom};
}

bool PoincareMap::stateOnZ(const Eigen::Vector3d& x, Eigen::VectorXd& q,
                           Eigen::VectorXd& qd) const {
    const StanceRoles& r = roles_.roles(common::Side::kLeft);
    const int n = model_.numDofs();
    const double theta = thetaSection();
    ReferenceSample s;
    ref_.atTheta(theta, common::Side::kLeft, roles_.legExchange(), s);
    const PartialJointController pj(ctl_params_.partial_joint);
    const Eigen::MatrixXd C = pj.outputMatrix(r, n);
    const Eigen::VectorXd ud = C * s.h, ud_theta = C * s.dh;  // u^d(θ*), ∂u^d/∂θ
    const auto& m1 = ctl_params_.partial_joint.m1;
    q = s.h;  // q12, q13 start at the reference's
    q[r.q2] = x[0];
    for (int k = 0; k < 10; ++k) {
        q[r.Q[static_cast<size_t>(k)]] = ud[k] - m1[static_cast<size_t>(k)] * x[0];  // eq. (32)
    }
    // θ = c_θ · q (eq. 8): the stance ankle pitch q3 takes up the rest.
    const int a3 = r.stance_ankle_pitch;
    const auto solveTheta = [&](Eigen::VectorXd& v, double target) {
        v[a3] = 0.0;
        v[a3] = (target - r.theta_coeff.dot(v)) / r.theta_coeff[a3];
    };
    solveTheta(q, theta);
    // Eq. (33): ξ_xy(q12, q13) = 0 by Newton with a difference Jacobian (2 × 2).
    const Eigen::Matrix3d Rd = model_.linkPose(s.h, r.swing_foot_link, r.stance_foot_link).linear();
    const int ia = r.swing_ankle_pitch, ib = r.swing_ankle_roll;
    const auto xi = [&](const Eigen::VectorXd& v) -> Eigen::Vector2d {
        return orientationError(model_.linkPose(v, r.swing_foot_link, r.stance_foot_link).linear(),
                                Rd)
            .head<2>();
    };
    bool solved = false;
    for (int it = 0; it < 30; ++it) {
        const Eigen::Vector2d e = xi(q);
        if (!e.allFinite()) return false;
        if (e.norm() < 1e-14) {
            solved = true;
            break;
        }
        Eigen::Matrix2d J;
        const double d = 1e-7;
        for (int c = 0; c < 2; ++c) {
            Eigen::VectorXd qp = q, qm = q;
            qp[c == 0 ? ia : ib] += d;
            qm[c == 0 ? ia : ib] -= d;
            J.col(c) = (xi(qp) - xi(qm)) / (2.0 * d);
        }
        const Eigen::FullPivLU<Eigen::Matrix2d> lu(J);
        if (!lu.isInvertible()) return false;
        const Eigen::Vector2d dq = lu.solve(-e);
        q[ia] += dq[0];
        q[ib] += dq[1];
        if (dq.norm() < 1e-15) {
            solved = e.norm() < 1e-11;
            break;
        }
    }
    if (!solved) return false;
    // Rates (eq. 35): Q̇ = ∂u^d/∂θ θ̇ − M1 q̇2, θ̇ = c_θ·q̇, then ξ̇_xy = ω^d − ω = 0 for q̇12, q̇13.
    qd.setZero(n);
    qd[r.q2] = x[1];
    for (int k = 0; k < 10; ++k) {
        qd[r.Q[static_cast<size_t>(k)]] = ud_theta[k] * x[2] - m1[static_cast<size_t>(k)] * x[1];
    }
    solveTheta(qd, x[2]);
    const Eigen::MatrixXd Jw =
        model_.frameJacobian(q, r.swing_foot_link, r.stance_foot_link).bottomRows(3);
    const Eigen::MatrixXd Jwd =
        model_.frameJacobian(s.h, r.swing_foot_link, r.stance_foot_link).bottomRows(3);
    const Eigen::Vector2d rhs = (Jwd * s.dh * x[2] - Jw * qd).head<2>();
    Eigen::Matrix2d Ja;
    Ja.col(0) = Jw.col(ia).head<2>();
    Ja.col(1) = Jw.col(ib).head<2>();
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(Ja);
    if (!lu.isInvertible()) return false;
    const Eigen::Vector2d v = lu.solve(rhs);
    qd[ia] = v[0];
    qd[ib] = v[1];
    return q.allFinite() && qd.allFinite();
}

PoincareStep PoincareMap::step(const Eigen::Vector3d& x, const Eigen::VectorXd& beta) const {
    PoincareStep out;
    Eigen::VectorXd q, qd;
    if (!x.allFinite() || !stateOnZ(x, q, qd)) {
        out.status = PoincareStatus::kInvalidStart;
        return out;
    }
    HybridRunOptions opt;
    opt.steps = 1;
    opt.start_mid_step = true;
    opt.stop_at_final_section = true;
    out.records = walker_.run(q, qd, common::Side::kLeft, opt, closed_loop_(beta));
    const auto& recs = out.records;
    if (recs.empty()) {
        out.status = PoincareStatus::kControllerFailed;
        return out;
    }
    for (const HybridStepRecord& r : recs) {
        if (r.controller_failed) {
            out.status = PoincareStatus::kControllerFailed;
            return out;
        }
        if (r.min_zmp_margin_m < params_.min_zmp_margin_m ||
            r.min_normal_force_n < params_.min_normal_force_n) {
            out.status = PoincareStatus::kContactLost;
            return out;
        }
    }
    if (!recs.front().landed) {
        out.status = PoincareStatus::kNoTouchdown;
        return out;
    }
    if (recs.size() < 2 || !recs[1].reached_section) {
        out.status = PoincareStatus::kNoSection;
        return out;
    }
    const HybridStepRecord& n = recs[1];
    const int q2 = roles_.roles(common::Side::kLeft).q2;
    out.x_next << n.q_section[q2], n.qd_section[q2], n.theta_rate_section;
    out.q0_start = sectionWalkingDirection(recs.front());
    out.q0_next = sectionWalkingDirection(n);
    out.status = PoincareStatus::kOk;
    return out;
}

PoincareJacobian PoincareMap::jacobian(const Eigen::Vector3d& x, double h) const {
    PoincareJacobian out;
    PoincareStatus failure = PoincareStatus::kOk;
    const VectorMap f = [&](const Eigen::VectorXd& xi) -> std::optional<Eigen::VectorXd> {
        const PoincareStep s = step(xi);
        if (s.status != PoincareStatus::kOk) {
            failure = s.status;
            return std::nullopt;
        }
        return Eigen::VectorXd(s.x_next);
    };
    const auto J = centralDifferenceJacobian(f, x, Eigen::Vector3d::Constant(h));
    if (!J) {
        out.status = failure;
        return out;
    }
    out.A = *J;
    eigenSummary(out.A, out.eigenvalues, out.max_abs_eigenvalue);
    out.status = PoincareStatus::kOk;
    return out;
}

PoincareFixedPoint PoincareMap::fixedPoint(const Eigen::Vector3d& x0) const {
    PoincareFixedPoint fp;
    fp.x = x0;
    for (int it = 0; it < params_.newton_max_iterations; ++it) {
        const PoincareStep s = step(fp.x);
        if (s.status != PoincareStatus::kOk) {
            fp.status = s.status;
            return fp;
        }
        const Eigen::Vector3d r = s.x_next - fp.x;
        fp.residual = r.norm();
        fp.iterations = it;
        if (fp.residual < params_.newton_tolerance && fp.jacobian.status == PoincareStatus::kOk) {
            fp.status = PoincareStatus::kOk;
            return fp;
        }
        fp.jacobian = jacobian(fp.x, params_.jacobian_step);
        if (fp.jacobian.status != PoincareStatus::kOk) {
            fp.status = fp.jacobian.status;
            return fp;
        }
        if (fp.residual < params_.newton_tolerance) {
            fp.status = PoincareStatus::kOk;
            return fp;
        }
        const Eigen::Matrix3d G = fp.jacobian.A - Eigen::Matrix3d::Identity();
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(G);
        if (!lu.isInvertible()) return fp;  // eigenvalue 1: no isolated fixed point
        fp.x -= lu.solve(r);
    }
    const PoincareStep s = step(fp.x);
    if (s.status == PoincareStatus::kOk) {
        fp.residual = (s.x_next - fp.x).norm();
        fp.iterations = params_.newton_max_iterations;
        if (fp.residual < params_.newton_tolerance) fp.status = PoincareStatus::kOk;
    }
    return fp;
}

}  // namespace stride::hzd
