// The control pipeline's latency on the rigid model (issue 15: the Bullet walk's q2 error doubled
// per step) and its compensation by LatencyPredictor.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <deque>

#include "adult_fixture.hpp"
#include "stride/hzd/hybrid_walker.hpp"
#include "stride/hzd/latency_predictor.hpp"
#include "stride/hzd/zmp_controller.hpp"

namespace stride::hzd {
namespace {

using test::adult;
using test::Adult;

// The prediction is the stance-rooted model integrated under the torques sent: against a
// 20-substep RK4 of the same torques from the same state, and the pass-through cases.
TEST(LatencyPredictor, IntegratesTheSentTorquesOverTheLatency) {
    const Adult& a = adult();
    TimeSample t0;
    a.ref.atPhase(0.3, t0);
    LatencyPredictorParams p;
    p.enabled = true;
    p.latency_ticks = 3;
    LatencyPredictor pred(a.model, a.roles, p);
    const int link = a.roles.roles(common::Side::kLeft).stance_foot_link;
    const auto n = t0.q.size();
    std::vector<Eigen::VectorXd> taus;
    for (int k = 0; k < 3; ++k) {
        // Gravity compensation plus a different push each tick.
        Eigen::VectorXd tau =
            a.model.inverseDynamics(link, t0.q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                                    Eigen::Vector3d(0, 0, -9.80665));
        tau += Eigen::VectorXd::LinSpaced(n, -2.0 + k, 3.0 - k);
        taus.push_back(tau);
    }
    LatencyPredictor::Input in;
    in.q = t0.q;
    in.qd = t0.qd;
    in.stance = common::Side::kLeft;
    // Fewer than latency_ticks torques known: the measured state.
    pred.sent(taus[0]);
    pred.sent(taus[1]);
    EXPECT_FALSE(pred.step(in).predicted);
    EXPECT_EQ(pred.step(in).q, t0.q);
    pred.sent(taus[2]);
    const auto out = pred.step(in);
    ASSERT_TRUE(out.predicted);
    Eigen::VectorXd q = t0.q, v = t0.qd, a1, a2, a3, a4;
    const double h = 0.001 / 20;
    for (const auto& tau : taus)
        for (int s = 0; s < 20; ++s) {
            stanceDynamics(a.model, link, q, v, tau, a1);
            stanceDynamics(a.model, link, q + 0.5 * h * v, v + 0.5 * h * a1, tau, a2);
            stanceDynamics(a.model, link, q + 0.5 * h * (v + 0.5 * h * a1), v + 0.5 * h * a2, tau,
                           a3);
            stanceDynamics(a.model, link, q + h * (v + 0.5 * h * a2), v + h * a3, tau, a4);
            q += h / 6.0 * (v + 2.0 * (v + 0.5 * h * a1) + 2.0 * (v + 0.5 * h * a2) + (v + h * a3));
            v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        }
    EXPECT_GT((out.q - t0.q).norm(), 1e-4);  // it moved
    EXPECT_LT((out.q - q).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((out.qd - v).cwiseAbs().maxCoeff(), 1e-6);
    // A stance change (an impact inside the horizon): the measured state until 3 new torques.
    in.stance = common::Side::kRight;
    EXPECT_FALSE(pred.step(in).predicted);
    // Disabled: always the measured state.
    p.enabled = false;
    LatencyPredictor off(a.model, a.roles, p);
    for (const auto& tau : taus) off.sent(tau);
    in.stance = common::Side::kLeft;
    EXPECT_FALSE(off.step(in).predicted);
}

// The proposed law on the rigid model with 1 ms zero-order-held torques, the controller seeing
// the state `latency` ticks old (the pipeline of the full group), with or without the predictor.
// Returns the per-step q2 error at the Poincaré section (fewer than `steps` entries: it fell).
std::vector<double> delayedWalk(int latency, bool compensate, int steps) {
    const Adult& a = adult();
    ZmpController ctl(a.model, a.roles, a.ref, a.sole.height_m, ZmpControllerParams{});
    LatencyPredictorParams pp;
    pp.enabled = compensate;
    pp.latency_ticks = latency;
    LatencyPredictor pred(a.model, a.roles, pp);
    HybridWalkerParams wp;
    wp.control_period_s = 0.001;
    HybridWalker walker(a.model, a.roles, a.ref, a.sole, wp);
    TimeSample t0;
    a.ref.atPhase(0.0, t0);
    std::deque<HybridState> seen;  // the samples on their way through the pipeline
    const auto records = walker.run(
        t0.q, t0.qd, common::Side::kLeft, steps, [&](const HybridState& st, Eigen::VectorXd& tau) {
            seen.push_back(st);
            while (static_cast<int>(seen.size()) > latency + 1) seen.pop_front();
            const HybridState& old = seen.front();
            const auto& p = pred.step({old.q, old.qd, old.stance, old.time_in_step_s});
            ZmpController::Input in;
            in.q = p.q;
            in.qd = p.qd;
            in.stance = old.stance;
            in.step_started = old.step_started;
            const auto& out = ctl.step(in);
            tau = out.tau;
            pred.sent(tau);
            return out.status == ZmpControlStatus::kOk;
        });
    const double theta_s = a.ref.thetaSection();
    const int q2 = a.roles.roles(common::Side::kLeft).q2;
    ReferenceSample ref_s;
    a.ref.atTheta(theta_s, common::Side::kLeft, a.roles.legExchange(), ref_s);
    std::vector<double> e;
    for (const HybridStepRecord& r : records)
        if (r.reached_section && r.min_zmp_margin_m > 0.0)
            e.push_back(r.q_section[q2] - ref_s.h[q2]);
    return e;
}

std::string show(const std::vector<double>& e) {
    std::string s;
    char b[32];
    for (double x : e) {
        std::snprintf(b, sizeof b, " %+.2e", x);
        s += b;
    }
    return s;
}

// Measurement (task: "find the cause"): the delay alone reproduces the Bullet walk's growing q2
// error on the rigid model, and the predictor removes it. STRIDE_HZD_LATENCY_TABLE=1 prints the
// per-step errors for latencies 0..4 ticks, with and without the predictor (a by-hand table).
TEST(LatencyPredictor, PipelineDelayDestabilisesTheRigidWalkAndThePredictorRestoresIt) {
    const int steps = 10;
    if (std::getenv("STRIDE_HZD_LATENCY_TABLE"))
        for (int l = 0; l <= 4; ++l)
            for (bool c : {false, true})
                std::printf("latency %d ticks, %s:%s\n", l, c ? "predicted" : "measured",
                            show(delayedWalk(l, c, steps)).c_str());
    const auto raw = delayedWalk(3, false, steps);
    const auto comp = delayedWalk(3, true, steps);
    std::printf("latency 3 ticks, measured state :%s\nlatency 3 ticks, predicted state:%s\n",
                show(raw).c_str(), show(comp).c_str());
    ASSERT_EQ(comp.size(), static_cast<size_t>(steps));
    for (double e : comp) EXPECT_LT(std::abs(e), 3e-3);  // the 1 ms hold alone: 2.1e-3
    // Without the predictor the error grows past the bound (or the walk ends early).
    double worst = 0.0;
    for (double e : raw) worst = std::max(worst, std::abs(e));
    EXPECT_TRUE(raw.size() < static_cast<size_t>(steps) || worst > 5e-3) << show(raw);
}

}  // namespace
}  // namespace stride::hzd
