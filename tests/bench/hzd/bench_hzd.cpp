// Compute time of one tick of the steering paper's controllers on the adult robot (the proposed
// law: 15 + 4 Newton–Euler passes, 4 Jacobians, a 14 × 14 LU; the classical law: one pass), at a
// state near the reference mid-step. Run: build/bin/bench_hzd.
#include <benchmark/benchmark.h>

#include "stride/hzd/computed_torque.hpp"
#include "stride/hzd/latency_predictor.hpp"
#include "stride/hzd/zmp_controller.hpp"

namespace {

using namespace stride;
using namespace stride::hzd;

const std::string kDir = std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/";

struct Setup {
    model::RobotModel model = model::RobotModel::fromUrdfFile(kDir + "robot.urdf");
    BipedRoles roles{model, LegNames::withPrefix("left_"), LegNames::withPrefix("right_")};
    ReferenceGait ref = ReferenceGait::readFile(kDir + "reference_gait.txt");
};

void BM_ZmpControllerTick(benchmark::State& state) {
    static const Setup s;
    ZmpController ctl(s.model, s.roles, s.ref, 0.05925, ZmpControllerParams{});
    TimeSample t;
    s.ref.atPhase(0.3, t);
    ZmpController::Input in;
    in.q = t.q;
    in.qd = t.qd;
    for (auto _ : state) {
        benchmark::DoNotOptimize(ctl.step(in).tau.data());
        in.step_started = false;
    }
}
BENCHMARK(BM_ZmpControllerTick);

void BM_ComputedTorqueTick(benchmark::State& state) {
    static const Setup s;
    ComputedTorqueController ctl(s.model, s.roles, s.ref, ComputedTorqueParams{});
    TimeSample t;
    s.ref.atPhase(0.3, t);
    ComputedTorqueController::Input in;
    in.q = t.q;
    in.qd = t.qd;
    in.time_in_step_s = 0.3 * s.ref.duration();
    for (auto _ : state) benchmark::DoNotOptimize(ctl.step(in).tau.data());
}
BENCHMARK(BM_ComputedTorqueTick);

// The latency predictor's tick (3 ticks of RK4 on the stance-rooted model: 12 mass matrices and
// Newton–Euler passes), added to the law's when walking_control.hzd.latency.enabled.
void BM_LatencyPredictorTick(benchmark::State& state) {
    static const Setup s;
    LatencyPredictorParams p;
    p.enabled = true;
    LatencyPredictor pred(s.model, s.roles, p);
    TimeSample t;
    s.ref.atPhase(0.3, t);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(t.q.size());
    for (int k = 0; k < p.latency_ticks; ++k) pred.sent(tau);
    const LatencyPredictor::Input in{t.q, t.qd, common::Side::kLeft, 0.1};
    for (auto _ : state) benchmark::DoNotOptimize(pred.step(in).q.data());
}
BENCHMARK(BM_LatencyPredictorTick);

}  // namespace
