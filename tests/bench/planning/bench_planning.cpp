// Step-timing QP (eq. 14), swing-height QP (eq. 17) and preview MPC ([13] of the step-timing
// paper, preview_mpc.hpp) solve times, in percent of the 5 ms control period. Run: bench_planning
// --benchmark_counters_tabular=true
//   pct_of_5ms: CPU time per solve in percent of the 5 ms period, aggregated over 10 repetitions
//   (mean, median, stddev, cv, p99, max);
//   *Latency benchmarks time each solve on its own (wall clock) and report the median / p99 /
//   max in µs and median / p99 in percent of 5 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "stride/planning/preview_mpc.hpp"
#include "stride/planning/step_planner.hpp"

namespace sp = stride::planning;

namespace {

constexpr double kPeriodS = 0.005;

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t i = static_cast<std::size_t>(std::min(q * (v.size() - 1), v.size() - 1.0));
    return v[i];
}

void addStatistics(benchmark::internal::Benchmark* b) {
    b->Repetitions(10)
        ->ReportAggregatesOnly(true)
        ->ComputeStatistics("p99", [](const std::vector<double>& v) { return percentile(v, 0.99); })
        ->ComputeStatistics("max", [](const std::vector<double>& v) { return percentile(v, 1.0); });
}

benchmark::Counter percentOfPeriod() {
    // kIsIterationInvariantRate|kInvert: elapsed / (value · iterations) with value = 5 ms / 100
    // gives the CPU time per solve in percent of the 5 ms control period.
    return benchmark::Counter(kPeriodS / 100.0, benchmark::Counter::kIsIterationInvariantRate |
                                                    benchmark::Counter::kInvert);
}

// Inputs seen by the step QP in a control loop: consecutive cycles of a step (DCM evolving
// along the LIPM solution), one disturbance per step episode (none, or a push of up to 15 cm
// of DCM error), both stances, 1 m/s and in place.
std::vector<sp::StepAdaptationInput> stepInputs() {
    std::vector<sp::StepAdaptationInput> in;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(-1, 1);
    const double w = sp::LipmParams{}.omega();
    sp::NominalStepParams np;
    for (int episode = 0; episode < 4; ++episode) {
        for (double v : {1.0, 0.0}) {
            for (stride::common::Side st :
                 {stride::common::Side::kLeft, stride::common::Side::kRight}) {
                const sp::NominalStep n = sp::computeNominalStep(np, w, {v, 0.0}, st);
                const Eigen::Vector2d push = episode == 0
                                                 ? Eigen::Vector2d::Zero()
                                                 : Eigen::Vector2d(0.15 * U(rng), 0.15 * U(rng));
                for (int k = 0; k < 40; ++k) {
                    sp::StepAdaptationInput x;
                    x.time_in_step_s = 0.2 * k / 40.0;
                    x.dcm_local_m = ((n.landing_m + n.dcm_offset_m) / n.tau + push) *
                                    std::exp(w * x.time_in_step_s);
                    x.stance = st;
                    x.nominal = n;
                    in.push_back(x);
                }
            }
        }
    }
    return in;
}

struct SwingInput {
    double t_prev, z, zd, zdd, T;
};

// States of a swing regenerated every 5 ms, including a shortened step (a push).
std::vector<SwingInput> swingInputs() {
    std::vector<SwingInput> out;
    sp::SwingTrajectory s;
    for (double T0 : {0.35, 0.5}) {
        s.start(Eigen::Vector3d::Zero());
        double T = T0;
        for (int k = 1; k * kPeriodS < T; ++k) {
            const double t_prev = s.previousTime();
            const sp::SwingState st = s.state();
            out.push_back(
                {t_prev, st.position_m.z(), st.velocity_m_s.z(), st.acceleration_m_s2.z(), T});
            if (k == 20) T = std::max(k * kPeriodS + 0.05, 0.2);
            s.update(k * kPeriodS, Eigen::Vector2d(0.3, 0.0), T);
        }
    }
    return out;
}

void BM_StepQpSolve(benchmark::State& state) {
    const bool warm = state.range(0) != 0;
    const auto inputs = stepInputs();
    sp::StepAdaptationQp qp({}, sp::StepLimits{}, sp::LipmParams{}.omega());
    std::size_t i = 0;
    long iterations = 0, solves = 0;
    for (auto _ : state) {
        if (!warm) qp.resetWarmStart();
        iterations += qp.solve(inputs[i]).qp_iterations;
        ++solves;
        i = (i + 1) % inputs.size();
    }
    state.counters["qp_iterations"] = static_cast<double>(iterations) / std::max(solves, 1L);
    // The QP's size, to compare with the preview MPC's (BM_PreviewMpcSolve): u_x, u_y, τ, b_x,
    // b_y; eq. (13) twice; bounds on u_x, u_y and τ.
    state.counters["qp_variables"] = qp.problem().numVariables();
    state.counters["qp_equalities"] = qp.problem().numEqualities();
    const auto& P = qp.problem();
    int bounded = 0;
    for (int k = 0; k < P.numVariables(); ++k)
        bounded += std::isfinite(P.lb[k]) || std::isfinite(P.ub[k]);
    state.counters["qp_inequalities"] = P.numInequalities() + bounded;  // two-sided rows/bounds
    state.counters["pct_of_5ms"] = percentOfPeriod();
    state.SetLabel(warm ? "warm start (planner default)" : "cold start");
}
BENCHMARK(BM_StepQpSolve)->Arg(1)->Arg(0)->Apply(addStatistics);

void BM_SwingQpSolve(benchmark::State& state) {
    const auto inputs = swingInputs();
    sp::VerticalSwingQp qp(sp::SwingParams{});
    std::size_t i = 0;
    for (auto _ : state) {
        const SwingInput& x = inputs[i];
        benchmark::DoNotOptimize(qp.solve(x.t_prev, x.z, x.zd, x.zdd, x.T));
        i = (i + 1) % inputs.size();
    }
    state.counters["pct_of_5ms"] = percentOfPeriod();
}
BENCHMARK(BM_SwingQpSolve)->Apply(addStatistics);

// Whole planner cycle: stage-2 QP + quintics + swing QP.
void BM_PlannerCycle(benchmark::State& state) {
    const auto inputs = stepInputs();
    sp::DcmStepPlanner planner;
    planner.reset(0.0, stride::common::Side::kLeft, {0.0, 0.1}, {-0.35, -0.1}, 0.0, {1.0, 0.0});
    int k = 0;
    for (auto _ : state) {
        const double t = kPeriodS * (k % 60);
        if (k % 60 == 0)
            planner.reset(0.0, stride::common::Side::kLeft, {0.0, 0.1}, {-0.35, -0.1}, 0.0,
                          {1.0, 0.0});
        const Eigen::Vector2d xi =
            Eigen::Vector2d(0.0, 0.1) +
            inputs[static_cast<std::size_t>(k % 40 + 40 * ((k / 60) % 4))].dcm_local_m;
        benchmark::DoNotOptimize(planner.update(t, xi, {1.0, 0.0}).touchdown_time_s);
        ++k;
    }
    state.counters["pct_of_5ms"] = percentOfPeriod();
}
BENCHMARK(BM_PlannerCycle)->Apply(addStatistics);

// Per-solve latency distribution (each solve timed on its own with steady_clock).
template <typename F>
void latency(benchmark::State& state, F&& solve_one) {
    std::vector<double> us;
    us.reserve(1 << 20);
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        solve_one();
        const auto t1 = std::chrono::steady_clock::now();
        if (us.size() < us.capacity())
            us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    const double med = percentile(us, 0.5), p99 = percentile(us, 0.99), mx = percentile(us, 1.0);
    state.counters["median_us"] = med;
    state.counters["p99_us"] = p99;
    state.counters["max_us"] = mx;
    state.counters["median_pct_of_5ms"] = 100.0 * med * 1e-6 / kPeriodS;
    state.counters["p99_pct_of_5ms"] = 100.0 * p99 * 1e-6 / kPeriodS;
}

void BM_StepQpLatency(benchmark::State& state) {
    const auto inputs = stepInputs();
    sp::StepAdaptationQp qp({}, sp::StepLimits{}, sp::LipmParams{}.omega());
    std::size_t i = 0;
    latency(state, [&] {
        benchmark::DoNotOptimize(qp.solve(inputs[i]).tau);
        i = (i + 1) % inputs.size();
    });
}
BENCHMARK(BM_StepQpLatency);

void BM_SwingQpLatency(benchmark::State& state) {
    const auto inputs = swingInputs();
    sp::VerticalSwingQp qp(sp::SwingParams{});
    std::size_t i = 0;
    latency(state, [&] {
        const SwingInput& x = inputs[i];
        benchmark::DoNotOptimize(qp.solve(x.t_prev, x.z, x.zd, x.zdd, x.T));
        i = (i + 1) % inputs.size();
    });
}
BENCHMARK(BM_SwingQpLatency);

// Preview MPC of the step-timing paper's reference [13] (preview_mpc.hpp), next to the step QP:
// in-place stepping states through a step (CoM on the in-place orbit, plus pushes of up to
// 0.4 m/s of CoM velocity), both stances. Each solve includes building the 16-sample prediction.
std::vector<sp::PreviewMpcInput> mpcInputs() {
    std::vector<sp::PreviewMpcInput> in;
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> U(-1, 1);
    const double w = sp::LipmParams{}.omega();
    for (int episode = 0; episode < 4; ++episode) {
        for (stride::common::Side st :
             {stride::common::Side::kLeft, stride::common::Side::kRight}) {
            const double side =
                st == stride::common::Side::kLeft ? -1.0 : 1.0;  // CoM towards the other foot
            sp::LipmState s;
            s.com_m = {0.0, side * 0.06};
            s.com_velocity_m_s = {0.0, -side * 0.2};
            if (episode > 0) s.com_velocity_m_s += Eigen::Vector2d(0.4 * U(rng), 0.4 * U(rng));
            for (int k = 0; k < 40; ++k) {
                sp::PreviewMpcInput x;
                x.time_in_step_s = 0.5 * k / 40.0;
                x.step_duration_s = 0.5;
                x.com_local = sp::integrateLipm(s, Eigen::Vector2d::Zero(), w, x.time_in_step_s);
                x.stance = st;
                in.push_back(x);
            }
        }
    }
    return in;
}

void BM_PreviewMpcSolve(benchmark::State& state) {
    const bool warm = state.range(0) != 0;
    const auto inputs = mpcInputs();
    sp::PreviewMpc mpc({}, sp::StepLimits{}, sp::LipmParams{}.omega());
    std::size_t i = 0;
    long iterations = 0, solves = 0;
    int max_vars = 0, max_rows = 0;
    for (auto _ : state) {
        if (!warm) mpc.resetWarmStart();
        const sp::PreviewMpcResult& r = mpc.solve(inputs[i]);
        iterations += r.qp_iterations;
        max_vars = std::max(max_vars, r.num_variables);
        max_rows = std::max(max_rows, r.num_inequalities);
        ++solves;
        i = (i + 1) % inputs.size();
    }
    state.counters["qp_iterations"] = static_cast<double>(iterations) / std::max(solves, 1L);
    state.counters["qp_variables"] = max_vars;
    state.counters["qp_inequalities"] = max_rows;  // two-sided rows, no variable bounds
    state.counters["qp_equalities"] = 0;
    state.counters["pct_of_5ms"] = percentOfPeriod();
    state.SetLabel(warm ? "warm start (bench default)" : "cold start");
}
BENCHMARK(BM_PreviewMpcSolve)->Arg(1)->Arg(0)->Apply(addStatistics);

void BM_PreviewMpcLatency(benchmark::State& state) {
    const auto inputs = mpcInputs();
    sp::PreviewMpc mpc({}, sp::StepLimits{}, sp::LipmParams{}.omega());
    std::size_t i = 0;
    latency(state, [&] {
        benchmark::DoNotOptimize(mpc.solve(inputs[i]).landing_local_m.x());
        i = (i + 1) % inputs.size();
    });
}
BENCHMARK(BM_PreviewMpcLatency);

}  // namespace
