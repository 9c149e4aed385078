#include "stride/lipm_bench/scenarios.hpp"

#include <cmath>
#include <cstdio>

namespace stride::lipm_bench {

LipmSimParams s6Params(double force_n, double control_rate_hz) {
    LipmSimParams p;
    p.control_rate_hz = control_rate_hz;
    p.velocity_m_s = Eigen::Vector2d(1.0, 0.0);
    p.first_stance = stride::common::Side::kLeft;
    p.duration_s = 5.0;
    p.push.enabled = true;
    p.push.start_time_s = 1.4;
    p.push.duration_s = 0.1;
    p.push.force_n = Eigen::Vector2d(0.0, -force_n);  // to the right
    p.planner.swing.enabled = true;
    return p;
}

S6Result runS6(const LipmSimParams& base) {
    S6Result r;
    LipmSimParams a = base;
    a.planner.adaptation.timing_adaptation_enabled = true;
    r.adaptive = runLipmWalk(a);
    LipmSimParams f = base;
    f.planner.adaptation.timing_adaptation_enabled = false;
    r.fixed = runLipmWalk(f);
    return r;
}

S7Params s7Params(double control_rate_hz) {
    S7Params s;
    s.base.control_rate_hz = control_rate_hz;
    s.base.velocity_m_s = Eigen::Vector2d::Zero();
    s.base.first_stance = stride::common::Side::kLeft;  // steps 0, 2, 4 ... are left stance
    s.base.planner.swing.enabled = false;               // no effect on the point-foot LIPM: faster
    s.base.record_samples = false;
    s.base.push.enabled = true;
    s.base.push.duration_s = 0.1;
    return s;
}

std::vector<Eigen::Vector2d> undisturbedOffsets(const LipmSimParams& base) {
    LipmSimParams p = base;
    p.push.enabled = false;
    p.reference_offsets_m.clear();
    const SimResult r = runLipmWalk(p);
    std::vector<Eigen::Vector2d> out(2, Eigen::Vector2d::Zero());
    if (r.steps.size() < 2) return out;
    for (std::size_t i = r.steps.size() - 2; i < r.steps.size(); ++i)
        out[r.steps[i].stance == stride::common::Side::kLeft ? 0 : 1] =
            r.steps[i].realised_offset_m;
    return out;
}

double maxRecoverablePush(const S7Params& s, double angle_rad, S7Controller controller) {
    LipmSimParams p = s.base;
    p.planner.adaptation.timing_adaptation_enabled = controller == S7Controller::kAdaptive;
    p.stepping =
        controller == S7Controller::kPreviewMpc ? Stepping::kPreviewMpc : Stepping::kStepAdaptation;
    p.push.start_step = s.push_step;
    const double t_nom = planning::computeNominalStep(p.planner.nominal, p.planner.lipm.omega(),
                                                      p.velocity_m_s, p.first_stance)
                             .duration_s;
    p.duration_s = s.push_step * t_nom + s.settle_time_s;
    if (controller == S7Controller::kPreviewMpc) p.reference_offsets_m = undisturbedOffsets(p);
    const Eigen::Vector2d dir(std::cos(angle_rad), std::sin(angle_rad));
    const auto recovers = [&](double f) {
        p.push.force_n = f * dir;
        const SimResult r = runLipmWalk(p);
        return !r.fallen && r.recovered;
    };
    double lo = 0.0, hi = s.force_upper_n;
    while (recovers(hi) && hi < 1e6) {
        lo = hi;
        hi *= 2.0;
    }
    while (hi - lo > s.force_tolerance_n) {
        const double mid = 0.5 * (lo + hi);
        (recovers(mid) ? lo : hi) = mid;
    }
    return lo;
}

std::vector<S7Row> runS7(const S7Params& s) {
    std::vector<S7Row> rows;
    for (double a = s.angle_min_deg; a <= s.angle_max_deg + 1e-9; a += s.angle_step_deg) {
        S7Row row;
        row.angle_deg = a;
        const double th = a * M_PI / 180.0;
        row.max_force_adaptive_n = maxRecoverablePush(s, th, S7Controller::kAdaptive);
        row.max_force_fixed_n = maxRecoverablePush(s, th, S7Controller::kFixedTiming);
        row.max_force_mpc_n = maxRecoverablePush(s, th, S7Controller::kPreviewMpc);
        rows.push_back(row);
    }
    return rows;
}

std::string formatS6Steps(const SimResult& r, const std::string& title) {
    std::string out = title + "\n";
    out +=
        " step stance  start_s    T_s  T_nom   u_x_m   u_y_m  b_x_real b_y_real  b_x_nom  b_y_nom  "
        "bounds\n";
    char buf[256];
    for (const StepRecord& s : r.steps) {
        std::string flags;
        const auto& a = s.hits;
        if (a.length_at_bound) flags += " L";
        if (a.width_at_max) flags += " Wmax";
        if (a.width_at_min) flags += " Wmin";
        if (a.duration_at_min) flags += " Tmin";
        if (a.duration_at_elapsed) flags += " T=t+m";
        if (!a.nominal_offset_met) flags += " b!";
        std::snprintf(buf, sizeof buf,
                      " %4d %-6s %7.3f %6.3f %6.3f %7.3f %7.3f %8.3f %8.3f %8.3f %8.3f %s\n",
                      s.index, stride::common::name(s.stance), s.start_time_s, s.duration_s,
                      s.nominal_duration_s, s.landing_local_m.x(), s.landing_local_m.y(),
                      s.realised_offset_m.x(), s.realised_offset_m.y(), s.nominal_offset_m.x(),
                      s.nominal_offset_m.y(), flags.c_str());
        out += buf;
    }
    out += " outcome: " + r.outcome() + "\n";
    return out;
}

std::string formatS7Table(const std::vector<S7Row>& rows) {
    std::string out =
        " theta_deg  adaptive_N  fixed_timing_N  preview_mpc_N  adaptive/fixed  adaptive/mpc\n";
    char buf[160];
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    for (const S7Row& r : rows) {
        std::snprintf(buf, sizeof buf, " %9.0f  %10.0f  %14.0f  %13.0f  %14.2f  %12.2f\n",
                      r.angle_deg, r.max_force_adaptive_n, r.max_force_fixed_n, r.max_force_mpc_n,
                      ratio(r.max_force_adaptive_n, r.max_force_fixed_n),
                      ratio(r.max_force_adaptive_n, r.max_force_mpc_n));
        out += buf;
    }
    return out;
}

}  // namespace stride::lipm_bench
