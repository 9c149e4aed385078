#include "stride/planning/step_adaptation.hpp"

#include <algorithm>
#include <cmath>

namespace stride::planning {

namespace {
enum Var { kUx = 0, kUy = 1, kTau = 2, kBx = 3, kBy = 4, kNumVars = 5 };
constexpr double kBoundTol = 1e-9;
constexpr double kMultiplierTol = 1e-9;
}  // namespace

StepAdaptationQp::StepAdaptationQp(const StepAdaptationParams& params, const StepLimits& limits,
                                   double omega)
    : params_(params), limits_(limits), omega_(omega) {
    qp_.resize(kNumVars, 2, 0);
    const double w[kNumVars] = {params_.weight_step_x, params_.weight_step_y, params_.weight_tau,
                                params_.weight_offset_x, params_.weight_offset_y};
    for (int i = 0; i < kNumVars; ++i) qp_.H(i, i) = 2.0 * w[i];
    // eq. (13) rows: u_x − k_x τ + b_x = 0, u_y − k_y τ + b_y = 0; k set per cycle.
    qp_.A_eq(0, kUx) = 1.0;
    qp_.A_eq(0, kBx) = 1.0;
    qp_.A_eq(1, kUy) = 1.0;
    qp_.A_eq(1, kBy) = 1.0;
    warm_start_.reserve(kNumVars);
}

const StepAdaptationResult& StepAdaptationQp::solve(const StepAdaptationInput& in) {
    const NominalStep& nom = in.nominal;
    const double t = in.time_in_step_s;
    StepAdaptationResult& r = result_;
    r = StepAdaptationResult{};

    // Duration bounds: never in the past, lifted when the step is overdue.
    double t_earliest = t + params_.min_time_to_touchdown_s;
    if (in.previous_step_duration_s > t && in.previous_step_duration_s < t_earliest)
        t_earliest = in.previous_step_duration_s;
    double t_lo = std::max(limits_.step_duration_min_s, t_earliest);
    double t_hi = limits_.step_duration_max_s;
    if (!params_.timing_adaptation_enabled) {
        r.duration_overdue = t_earliest > nom.duration_s;
        t_lo = t_hi = std::max(nom.duration_s, t_earliest);
    }
    if (t_hi < t_lo) {
        r.duration_overdue = true;
        t_hi = t_lo;
    }
    qp_.lb[kTau] = std::exp(omega_ * t_lo);
    qp_.ub[kTau] = std::exp(omega_ * t_hi);

    // Landing bounds in the stance frame, mirrored by the stance foot.
    const bool left = in.stance == common::Side::kLeft;
    double y_lo = left ? -limits_.step_width_max_m : limits_.step_width_min_m;
    double y_hi = left ? -limits_.step_width_min_m : limits_.step_width_max_m;
    double x_lo = limits_.step_length_min_m, x_hi = limits_.step_length_max_m;
    if (!params_.location_adaptation_enabled) {
        x_lo = x_hi = std::clamp(nom.landing_m.x(), x_lo, x_hi);
        y_lo = y_hi = std::clamp(nom.landing_m.y(), y_lo, y_hi);
    }
    qp_.lb[kUx] = x_lo;
    qp_.ub[kUx] = x_hi;
    qp_.lb[kUy] = y_lo;
    qp_.ub[kUy] = y_hi;
    // b stays free: it is the relaxation that keeps eq. (13) always satisfiable.

    // eq. (13): k = (ξ_mea − u0) e^{−ω0 t}.
    const Eigen::Vector2d k = in.dcm_local_m * std::exp(-omega_ * t);
    qp_.A_eq(0, kTau) = -k.x();
    qp_.A_eq(1, kTau) = -k.y();
    qp_.b_eq.setZero();

    // Cost Σ α (x − nom)²: g = −2 α nom (H = 2 diag α set in the constructor).
    const double nominal[kNumVars] = {nom.landing_m.x(), nom.landing_m.y(), nom.tau,
                                      nom.dcm_offset_m.x(), nom.dcm_offset_m.y()};
    for (int i = 0; i < kNumVars; ++i) qp_.g[i] = -qp_.H(i, i) * nominal[i];

    const math::QpStatus st = solver_.solve(qp_, warm_start_, qp_result_);
    r.status = st;
    r.qp_iterations = qp_result_.iterations;
    if (st == math::QpStatus::kOptimal) {
        warm_start_ = qp_result_.active_set;
        const Eigen::VectorXd& x = qp_result_.x;
        r.landing_local_m = Eigen::Vector2d(x[kUx], x[kUy]);
        r.tau = x[kTau];
        r.dcm_offset_m = Eigen::Vector2d(x[kBx], x[kBy]);
    } else {
        // Only reachable with invalid input (e.g. NaN DCM): keep walking nominally.
        warm_start_.clear();
        r.fallback_used = true;
        r.landing_local_m = Eigen::Vector2d(std::clamp(nom.landing_m.x(), x_lo, x_hi),
                                            std::clamp(nom.landing_m.y(), y_lo, y_hi));
        r.tau = std::clamp(nom.tau, qp_.lb[kTau], qp_.ub[kTau]);
        r.dcm_offset_m = nom.dcm_offset_m;
    }
    r.step_duration_s = std::log(r.tau) / omega_;
    r.time_to_touchdown_s = r.step_duration_s - t;
    r.offset_error_m = r.dcm_offset_m - nom.dcm_offset_m;
    r.nominal_offset_met = r.offset_error_m.cwiseAbs().maxCoeff() <= params_.offset_tolerance_m;

    // A bound counts as hit when the solution is on it and it is binding (nonzero multiplier):
    // a nominal value that merely coincides with a bound (e.g. T_nom = t + margin on the last
    // cycle of an undisturbed step) is not reported.
    const auto binding = [&](int var) {
        return st == math::QpStatus::kOptimal && std::abs(qp_result_.y_bound[var]) > kMultiplierTol;
    };
    const auto at = [](double v, double b) {
        return std::abs(v - b) <= kBoundTol * (1 + std::abs(b));
    };
    const bool ux_bound = binding(kUx), uy_bound = binding(kUy);
    const bool tau_bound = params_.timing_adaptation_enabled && binding(kTau);
    r.length_at_bound = ux_bound && (at(r.landing_local_m.x(), limits_.step_length_min_m) ||
                                     at(r.landing_local_m.x(), limits_.step_length_max_m));
    r.width_at_min = uy_bound && at(std::abs(r.landing_local_m.y()), limits_.step_width_min_m);
    r.width_at_max = uy_bound && at(std::abs(r.landing_local_m.y()), limits_.step_width_max_m);
    const bool at_elapsed =
        t_earliest > limits_.step_duration_min_s && at(r.step_duration_s, t_earliest);
    r.duration_at_elapsed = tau_bound && at_elapsed;
    r.duration_at_min =
        tau_bound && !at_elapsed && at(r.step_duration_s, limits_.step_duration_min_s);
    r.duration_at_max = tau_bound && at(r.step_duration_s, limits_.step_duration_max_s);
    return r;
}

}  // namespace stride::planning
