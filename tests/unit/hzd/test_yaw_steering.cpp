// Event-based yaw steering of the steering paper §7 on the rigid model: u_s (eq. 44–45), the
// steered law against the plain one at β = 0, the linear design (A^e with its eigenvalue 1,
// F, K by DLQR with r = 5, closed-loop eigenvalues) and a run: from an initial heading error the
// steered model's walking direction returns to the x axis.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "adult_fixture.hpp"
#include "stride/hzd/yaw_steering.hpp"

namespace stride::hzd {
namespace {

using test::adult;

TEST(EventSteeringTerm, ZeroUntilThetaSThenBetaAtThetaF) {
    Eigen::VectorXd beta(10);
    for (int k = 0; k < 10; ++k) beta[k] = 0.01 * (k - 4);
    Eigen::VectorXd v, d1, d2, vp, vm, d1p, d1m, tmp;
    const double ts = 0.04, tf = 0.14;
    eventSteeringTerm(beta, ts, tf, ts - 0.01, v, d1, d2);
    EXPECT_EQ(v.norm() + d1.norm() + d2.norm(), 0.0);
    eventSteeringTerm(beta, ts, tf, ts, v, d1, d2);  // C² join (eq. 45)
    EXPECT_EQ(v.norm() + d1.norm() + d2.norm(), 0.0);
    eventSteeringTerm(beta, ts, tf, tf, v, d1, d2);
    EXPECT_LT((v - beta).norm(), 1e-15);
    const double th = 0.1, e = 1e-6;
    eventSteeringTerm(beta, ts, tf, th, v, d1, d2);
    eventSteeringTerm(beta, ts, tf, th + e, vp, d1p, tmp);
    eventSteeringTerm(beta, ts, tf, th - e, vm, d1m, tmp);
    EXPECT_LT((d1 - (vp - vm) / (2 * e)).norm(), 1e-8);
    EXPECT_LT((d2 - (d1p - d1m) / (2 * e)).norm(), 1e-6);
}

TEST(ZmpController, EventSteeringTermActsOnlyOnTheJointRowsAfterTheSection) {
    // u_s (eq. 43-45) with beta = 0, or before theta_s = theta*, leaves the proposed law exactly
    // as without it; past theta_s a non-zero beta changes the torques.
    const auto& a = adult();
    const ZmpControllerParams p;
    ZmpController plain(a.model, a.roles, a.ref, a.sole.height_m, p);
    ZmpController steered(a.model, a.roles, a.ref, a.sole.height_m, p);
    const double theta_s = a.ref.thetaSection();
    TimeSample t;
    int after_section = 0;
    for (double s : {0.0, 0.2, 0.5, 0.8, 0.9}) {
        a.ref.atPhase(s, t);
        ZmpController::Input in;
        in.q = t.q;
        in.q[a.roles.roles(stride::common::Side::kLeft).q2] += 0.01;  // off the reference
        in.qd = t.qd;
        in.stance = stride::common::Side::kLeft;
        in.step_started = s == 0.0;
        const auto& po = plain.step(in);
        const Eigen::VectorXd tau = po.tau;
        const double theta = po.theta;
        in.beta = Eigen::VectorXd::Constant(10, 0.05);
        const auto& out = steered.step(in);
        ASSERT_EQ(out.status, ZmpControlStatus::kOk);
        if (theta <= theta_s) {
            EXPECT_EQ((out.tau - tau).norm(), 0.0) << s;
        } else {
            ++after_section;
            EXPECT_GT((out.tau - tau).norm(), 1e-6) << s;
        }
    }
    EXPECT_GT(after_section, 0);
    ZmpController::Input bad;
    a.ref.atPhase(0.5, t);
    bad.q = t.q;
    bad.qd = t.qd;
    bad.beta = Eigen::VectorXd::Zero(3);  // not one per Q output
    EXPECT_EQ(steered.step(bad).status, ZmpControlStatus::kInvalidInput);
}

// The design and the run share one fixture (each map evaluation is one rigid-model step).
struct Steering {
    ZmpControllerParams ctl;
    PoincareMapParams pm;
    YawSteeringParams ys;
    PoincareMap map;
    YawSteeringDesign design;
    Steering()
        : map(adult().model, adult().roles, adult().ref, adult().sole, ctl, pm,
              steeredClosedLoop(adult().model, adult().roles, adult().ref, adult().sole.height_m,
                                ctl)) {
        const PoincareFixedPoint fp = map.fixedPoint(map.referencePoint());
        design = designYawSteering(map, fp.x, ys);
    }
};

const Steering& steering() {
    static const Steering s;
    return s;
}

void printEig(const char* name, const Eigen::VectorXcd& ev) {
    std::printf("%s:", name);
    for (Eigen::Index i = 0; i < ev.size(); ++i)
        std::printf(" %+.4f%+.4fi", ev[i].real(), ev[i].imag());
    std::printf("\n");
}

TEST(YawSteering, ExtendedMapHasEigenvalueOneAndTheDlqrGainStabilisesIt) {
    const Steering& s = steering();
    const YawSteeringDesign& d = s.design;
    ASSERT_EQ(d.status, PoincareStatus::kOk) << toString(d.status);
    printEig("eig A^e", d.eig_Ae);
    printEig("eig (A_loc - F_loc K), per-stance map (run)", d.eig_closed);
    printEig("eig (A^e - F K_paper), eq. (48) form", d.eig_paper);
    double dist_to_one = 1e9, max_closed = 0.0, max_paper = 0.0;
    for (Eigen::Index i = 0; i < 4; ++i) {
        dist_to_one = std::min(dist_to_one, std::abs(d.eig_Ae[i] - 1.0));
        max_closed = std::max(max_closed, std::abs(d.eig_closed[i]));
        max_paper = std::max(max_paper, std::abs(d.eig_paper[i]));
    }
    EXPECT_LT(dist_to_one, 1e-12);  // eq. (42)
    EXPECT_LT(max_closed, 1.0);
    EXPECT_LT(max_paper, 1.0);
    // The heading responds to β: F's last row is not zero (u_s turns the robot).
    EXPECT_GT(d.F.row(3).norm(), 1e-3);
    EXPECT_EQ(d.K.rows(), 10);
    EXPECT_EQ(d.K.cols(), 4);
}

// Runs `steps` steps from the reference's start with the stance foot turned by `yaw0`, the target
// direction C (eq. 49); returns the heading error q0 − (C + q0*(stance)) at each section and,
// if given, the saturated error the law used (eq. 51).
std::vector<double> headingErrors(bool steer, double yaw0, int steps, double c_rad = 0.0,
                                  std::vector<double>* used = nullptr) {
    const auto& a = adult();
    const Steering& s = steering();
    HybridWalker walker(a.model, a.roles, a.ref, a.sole, s.pm.walker);
    YawSteeringParams ys = s.ys;
    if (const char* e = std::getenv("STRIDE_HZD_QSAT_DEG"))
        ys.q_sat_rad = std::atof(e) * M_PI / 180;
    YawSteering law(a.model, a.roles, a.ref, a.sole.height_m, s.ctl, s.design, ys);
    law.setTarget(c_rad);
    ZmpController plain(a.model, a.roles, a.ref, a.sole.height_m, s.ctl);
    std::vector<double> errors;
    HybridRunOptions opt;
    opt.steps = steps;
    opt.stance_foot_world.linear() =
        Eigen::AngleAxisd(yaw0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    opt.on_section = [&](const HybridStepRecord& r) {
        const double q0 = sectionWalkingDirection(r);
        const double sigma = r.stance == stride::common::Side::kLeft ? 1.0 : -1.0;
        errors.push_back(q0 - c_rad - sigma * s.design.w_star);
        if (steer) {
            law.onSection(r);
            if (used) used->push_back(law.lastHeadingError());
        }
    };
    const HybridWalker::Controller plain_ctl = zmpLawController(plain);
    TimeSample t0;
    a.ref.atPhase(0.0, t0);
    const auto recs = walker.run(t0.q, t0.qd, stride::common::Side::kLeft, opt,
                                 steer ? law.controller() : plain_ctl);
    EXPECT_EQ(static_cast<int>(recs.size()), steps);
    for (const auto& r : recs) EXPECT_GT(r.min_zmp_margin_m, 0.0);
    return errors;
}

TEST(YawSteering, WalkingDirectionReturnsToTheXAxisOnTheModel) {
    const double yaw0 = 6.0 * M_PI / 180.0;  // below Q_sat: the linear law
    const int steps = 10;
    const std::vector<double> free = headingErrors(false, yaw0, steps);
    const std::vector<double> steered = headingErrors(true, yaw0, steps);
    ASSERT_EQ(free.size(), static_cast<size_t>(steps));
    ASSERT_EQ(steered.size(), static_cast<size_t>(steps));
    for (int k = 0; k < steps; ++k) {
        std::printf("step %d: heading error free %+.3f deg, steered %+.3f deg\n", k,
                    free[k] * 180 / M_PI, steered[k] * 180 / M_PI);
    }
    // Without u_s the heading error stays (eigenvalue 1); with it, it goes to zero.
    EXPECT_GT(std::abs(free.back()), 0.5 * yaw0);
    EXPECT_LT(std::abs(steered.back()), 0.1 * yaw0);
    EXPECT_LT(std::abs(steered[steps - 2]), 0.2 * yaw0);
}

TEST(YawSteering, TurnsToANewDirectionUnderTheSaturation) {
    // C = 25° (eq. 49) from a walk along x: the error exceeds Q_sat (5°) at first, so the law acts
    // on ±Q_sat (eq. 51) and turns the robot step by step until the error is inside the linear
    // range, the ZMP inside the sole throughout. STRIDE_HZD_QSAT_DEG=9 runs the paper's value by
    // hand (a fall at the third step; 7°: the ZMP leaves the sole).
    const double c = 25.0 * M_PI / 180.0;
    const int steps = 14;
    std::vector<double> used;
    const std::vector<double> e = headingErrors(true, 0.0, steps, c, &used);
    ASSERT_EQ(e.size(), static_cast<size_t>(steps));
    for (int k = 0; k < steps; ++k) std::printf("step %d: error %+.3f deg\n", k, e[k] * 180 / M_PI);
    EXPECT_NEAR(e.front(), -c, 0.02);
    EXPECT_GT(std::abs(used.front()), steering().ys.q_sat_rad);  // saturated at the start
    EXPECT_LT(std::abs(e.back()), 0.5 * M_PI / 180.0);
    for (int k = 1; k < 4; ++k) EXPECT_LT(std::abs(e[k]), std::abs(e[k - 1]));  // turning
}

}  // namespace
}  // namespace stride::hzd
