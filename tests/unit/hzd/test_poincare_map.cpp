// The restricted Poincaré map of the steering paper §5 (PoincareMap): the finite-difference
// Jacobian code on known maps, the state on S_θ ∩ Z (eq. 32–35) against the controller's own
// outputs, exact events of HybridWalker, and on the adult robot's reference: x* by Newton, A^z
// and its eigenvalues for M1 = 0 (unstable, as in the paper's Fig. 5) and the default M1
// (stable), the step-size study, and a start that cannot complete a step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "adult_fixture.hpp"
#include "stride/hzd/poincare_map.hpp"

namespace stride::hzd {
namespace {

using test::adult;

TEST(CentralDifferenceJacobian, ExactOnAffineAndQuadraticMaps) {
    Eigen::Matrix3d A;
    A << 0.5, -1.0, 2.0, 0.1, 0.9, -0.3, 3.0, 0.0, -0.7;
    const Eigen::Vector3d b(0.2, -0.4, 1.0);
    const VectorMap affine = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
        return Eigen::VectorXd(A * x + b);
    };
    const Eigen::Vector3d x0(0.3, -0.2, 0.5);
    for (double h : {1e-1, 1e-3, 1e-5}) {
        const auto J = centralDifferenceJacobian(affine, x0, Eigen::Vector3d::Constant(h));
        ASSERT_TRUE(J);
        EXPECT_LT((*J - A).norm(), 1e-9 / h * 1e-1 + 1e-12) << h;
    }
    // Central differences are exact for quadratics (the error term is the third derivative):
    // f(x) = [x0 x1, x2², x0 + x1 x2], J = [[x1, x0, 0], [0, 0, 2 x2], [1, x2, x1]].
    const VectorMap quad = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
        return Eigen::Vector3d(x[0] * x[1], x[2] * x[2], x[0] + x[1] * x[2]);
    };
    Eigen::Matrix3d Jq;
    Jq << x0[1], x0[0], 0, 0, 0, 2 * x0[2], 1, x0[2], x0[1];
    const auto J = centralDifferenceJacobian(quad, x0, Eigen::Vector3d(0.1, 0.2, 0.05));
    ASSERT_TRUE(J);
    EXPECT_LT((*J - Jq).norm(), 1e-13);
    // A cubic leaves h² f'''/6: the error shrinks by 100 per factor 10 in h.
    const VectorMap cubic = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
        return Eigen::VectorXd::Constant(1, x[0] * x[0] * x[0]);
    };
    const Eigen::VectorXd x1 = Eigen::VectorXd::Constant(1, 0.7);
    const double e1 =
        (*centralDifferenceJacobian(cubic, x1, Eigen::VectorXd::Constant(1, 1e-2)))(0, 0) -
        3 * 0.49;
    EXPECT_NEAR(e1, 1e-4, 1e-12);  // h² (f''' = 6) / 6
    // A failing evaluation is reported, not differenced.
    const VectorMap failing = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
        if (x[1] > 0.0) return std::nullopt;
        return Eigen::VectorXd(x);
    };
    EXPECT_FALSE(centralDifferenceJacobian(failing, Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Constant(1e-3)));
}

// The shared map objects of the adult tests (each evaluation of P^z is one rigid-model step).
struct Maps {
    ZmpControllerParams nominal, zero;
    PoincareMapParams params;
    Maps() { zero.partial_joint.m1.assign(10, 0.0); }
};

TEST(PoincareMap, StateOnTheZeroDynamicsManifold) {
    const auto& a = adult();
    const Maps m;
    const PoincareMap map(a.model, a.roles, a.ref, a.sole, m.nominal, m.params);
    const Eigen::Vector3d x = map.referencePoint() + Eigen::Vector3d(0.004, -0.03, 0.02);
    Eigen::VectorXd q, qd;
    ASSERT_TRUE(map.stateOnZ(x, q, qd));
    const StanceRoles& r = a.roles.roles(stride::common::Side::kLeft);
    EXPECT_DOUBLE_EQ(q[r.q2], x[0]);
    EXPECT_DOUBLE_EQ(qd[r.q2], x[1]);
    EXPECT_NEAR(r.theta_coeff.dot(q), map.thetaSection(), 1e-14);
    EXPECT_NEAR(r.theta_coeff.dot(qd), x[2], 1e-14);
    // The controller sees zero output errors and rates (Z of §5.1): y_3 = u − u^d, ξ_xy, ξ̇_xy.
    ZmpController ctl(a.model, a.roles, a.ref, a.sole.height_m, m.nominal);
    ZmpController::Input in;
    in.q = q;
    in.qd = qd;
    in.stance = stride::common::Side::kLeft;
    const auto& out = ctl.step(in);
    ASSERT_EQ(out.status, ZmpControlStatus::kOk);
    EXPECT_LT(out.y3.cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT(out.xi.head<2>().norm(), 1e-13);
    SwingAnkleController ankle(a.model, m.nominal.swing_ankle);
    ReferenceSample s;
    a.ref.atTheta(map.thetaSection(), stride::common::Side::kLeft, a.roles.legExchange(), s);
    TrackingInput ti{&q, &qd, &s.h, &s.dh, &s.ddh, map.thetaSection(), x[2], &r, nullptr};
    SwingAnkleController::Output ao;
    ankle.step(ti, ao);
    EXPECT_LT(ao.xi_rate.head<2>().norm(), 1e-13);
    PartialJointController pj(m.nominal.partial_joint);
    Eigen::VectorXd y, yd;
    pj.error(ti, y, yd);
    EXPECT_LT(yd.cwiseAbs().maxCoeff(), 1e-13);
}

TEST(PoincareMap, EventsAreLocatedInsideTheTick) {
    const auto& a = adult();
    const Maps m;
    const PoincareMap map(a.model, a.roles, a.ref, a.sole, m.nominal, m.params);
    const PoincareStep s = map.step(map.referencePoint());
    ASSERT_EQ(s.status, PoincareStatus::kOk);
    ASSERT_EQ(s.records.size(), 2u);
    const HybridStepRecord& first = s.records[0];
    ASSERT_TRUE(first.landed);
    const StanceRoles& r = a.roles.roles(stride::common::Side::kLeft);
    EXPECT_NEAR(map.walker().swingSoleHeight(r, first.q_minus), 0.0, 1e-9);
    const HybridStepRecord& next = s.records[1];
    EXPECT_EQ(next.stance, stride::common::Side::kRight);
    EXPECT_NEAR(r.theta_coeff.dot(next.q_section), map.thetaSection(), 1e-9);  // mirrored to left
    // Section to touchdown plus touchdown to section: one nominal step (T = 0.400 s).
    EXPECT_NEAR(first.duration_s + next.time_section_s, a.ref.duration(), 2e-3);
    // The new stance foot lands one step ahead; the walking direction at the section alternates
    // with the stance (the gait's hip yaw), by symmetry about the x axis: q0_R = −q0_L.
    EXPECT_GT(next.stance_foot_world.translation().x(), 0.2);
    EXPECT_NEAR(s.q0_next, -s.q0_start, 1e-4);
    EXPECT_LT(std::abs(s.q0_start), 0.02);
}

TEST(PoincareMap, ReferenceIsAFixedPointAndTheDefaultM1IsStable) {
    const auto& a = adult();
    const Maps m;
    const PoincareMap map(a.model, a.roles, a.ref, a.sole, m.nominal, m.params);
    const Eigen::Vector3d xr = map.referencePoint();
    const PoincareFixedPoint fp = map.fixedPoint(xr);
    ASSERT_EQ(fp.status, PoincareStatus::kOk) << toString(fp.status);
    EXPECT_LT(fp.residual, m.params.newton_tolerance);
    EXPECT_LE(fp.iterations, 4);
    // x* is the reference's x up to the model's periodicity error (the reference is periodic to
    // 4.6e-7 rad/s; the ZMP^d table and RK4 add the rest).
    EXPECT_LT((fp.x - xr).norm(), 2e-4);
    const PoincareJacobian& J = fp.jacobian;
    ASSERT_EQ(J.status, PoincareStatus::kOk);
    std::printf("M1(6) = -2: x* = [%.6f %.6f %.6f], max|lambda| %.4f\n", fp.x[0], fp.x[1], fp.x[2],
                J.max_abs_eigenvalue);
    // Measured: −0.558 ± 0.238i, 0.786.
    EXPECT_LT(J.max_abs_eigenvalue, 0.85);
    EXPECT_GT(J.max_abs_eigenvalue, 0.7);
}

TEST(PoincareMap, ZeroM1IsUnstable) {
    const auto& a = adult();
    const Maps m;
    const PoincareMap map(a.model, a.roles, a.ref, a.sole, m.zero, m.params);
    const PoincareJacobian J = map.jacobian(map.referencePoint(), m.params.jacobian_step);
    ASSERT_EQ(J.status, PoincareStatus::kOk);
    // Measured: −3.10, −0.31, 0.81 — the paper's Fig. 5 finds M1 = 0 unstable too.
    EXPECT_GT(J.max_abs_eigenvalue, 2.5);
    // And the map agrees with a run: a small q2 error at the section grows step by step.
    Eigen::Vector3d dx(1e-4, 0.0, 0.0), x = map.referencePoint() + dx;
    const Eigen::Vector3d xr = map.referencePoint();
    double prev = 1e-4;
    for (int k = 0; k < 2; ++k) {
        const PoincareStep s = map.step(x);
        ASSERT_EQ(s.status, PoincareStatus::kOk);
        const double err = (s.x_next - xr).norm();
        EXPECT_GT(err, 1.5 * prev);
        prev = err;
        x = s.x_next;
    }
}

// The M1 sweep's choice (libs/hzd/README.md, Fig. 5 table): M1(6) = −3 (URDF signs; the swing hip
// yaw absorbs the q2 error) has the smallest max|λ| on the j = 6 line, in the middle of its stable
// interval [−4, −2]; the paper's value M1(6) = 5 (−5 here) is unstable on this reference.
TEST(PoincareMap, SweepChoiceIsStableAndThePapersValueIsNot) {
    const auto& a = adult();
    const Maps m;
    ZmpControllerParams chosen = m.zero, papers = m.zero;
    chosen.partial_joint.m1[5] = -3.0;
    papers.partial_joint.m1[5] = -5.0;
    const PoincareMap good(a.model, a.roles, a.ref, a.sole, chosen, m.params);
    const PoincareJacobian Jg = good.jacobian(good.referencePoint(), m.params.jacobian_step);
    ASSERT_EQ(Jg.status, PoincareStatus::kOk);
    EXPECT_LT(Jg.max_abs_eigenvalue, 0.75);  // measured 0.718 (0.02 ± 0.36i, 0.718)
    const PoincareMap bad(a.model, a.roles, a.ref, a.sole, papers, m.params);
    const PoincareJacobian Jb = bad.jacobian(bad.referencePoint(), m.params.jacobian_step);
    ASSERT_EQ(Jb.status, PoincareStatus::kOk);
    EXPECT_GT(Jb.max_abs_eigenvalue, 1.5);  // measured 2.09
}

TEST(PoincareMap, DominantEigenvalueIsStableOverTheDifferenceStep) {
    const auto& a = adult();
    const Maps m;
    const PoincareMap map(a.model, a.roles, a.ref, a.sole, m.nominal, m.params);
    // README table: 1e-2 … 1e-7 move max|λ| between 0.7842 and 0.7859.
    double lo = 1e9, hi = 0.0;
    for (double h : {1e-3, 1e-5, 1e-7}) {
        const PoincareJacobian J = map.jacobian(map.referencePoint(), h);
        ASSERT_EQ(J.status, PoincareStatus::kOk) << h;
        lo = std::min(lo, J.max_abs_eigenvalue);
        hi = std::max(hi, J.max_abs_eigenvalue);
    }
    EXPECT_LT(hi - lo, 5e-3);
}

TEST(PoincareMap, AStartThatCannotCompleteAStepIsReported) {
    const auto& a = adult();
    const Maps m;
    const PoincareMap map(a.model, a.roles, a.ref, a.sole, m.nominal, m.params);
    // θ̇ far too small: the robot falls back before the touchdown.
    Eigen::Vector3d x = map.referencePoint();
    x[2] = 0.02;
    const PoincareStep slow = map.step(x);
    EXPECT_NE(slow.status, PoincareStatus::kOk) << toString(slow.status);
    // A large lateral rate throws the ZMP out of the sole.
    x = map.referencePoint();
    x[1] += 3.0;
    const PoincareStep pushed = map.step(x);
    EXPECT_NE(pushed.status, PoincareStatus::kOk) << toString(pushed.status);
    // Non-finite input: no state on Z.
    EXPECT_EQ(map.step(Eigen::Vector3d(NAN, 0, 0)).status, PoincareStatus::kInvalidStart);
}

}  // namespace
}  // namespace stride::hzd
