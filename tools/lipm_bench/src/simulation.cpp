#include "stride/lipm_bench/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stride::lipm_bench {

namespace sp = stride::planning;

namespace {

// CoM on the periodic orbit of the nominal gait (so plots start without a transient). Over one
// step with DCM offset b0 the CoM relative to the stance foot maps c → c/τ + (b0/2)(τ − 1/τ);
// the 2-step fixed point per axis solves a scalar linear equation.
Eigen::Vector2d periodicComOffset(const sp::NominalStep& first, const sp::NominalStep& second,
                                  const Eigen::Vector2d& b_first, const Eigen::Vector2d& b_second) {
    Eigen::Vector2d c;
    for (int a = 0; a < 2; ++a) {
        const double t1 = first.tau, t2 = second.tau;
        const double p1 = 0.5 * b_first[a] * (t1 - 1 / t1) - first.landing_m[a];
        const double p2 = 0.5 * b_second[a] * (t2 - 1 / t2) - second.landing_m[a];
        // c0 = ((c0/t1 + p1)/t2 + p2)
        c[a] = (p1 / t2 + p2) / (1.0 - 1.0 / (t1 * t2));
    }
    return c;
}

}  // namespace

const char* toString(Stepping s) {
    return s == Stepping::kPreviewMpc ? "preview MPC" : "step adaptation";
}

std::string SimResult::outcome() const {
    char buf[512];
    std::string bounds;
    const auto add = [&](int n, const char* what) {
        if (n > 0) {
            char b[96];
            std::snprintf(b, sizeof b, "%s%s x%d", bounds.empty() ? "" : ", ", what, n);
            bounds += b;
        }
    };
    add(steps_length_at_bound, "step length at L bound");
    add(steps_width_at_max, "width at W_max");
    add(steps_width_at_min, "width at W_min");
    add(steps_duration_at_min, "T at T_min");
    add(steps_duration_at_elapsed, "T at elapsed+margin");
    add(steps_offset_missed, "DCM offset not met");
    if (fallen) {
        std::snprintf(buf, sizeof buf, "FELL at t = %.3f s (DCM diverged); bounds hit: %s",
                      fall_time_s, bounds.empty() ? "none" : bounds.c_str());
    } else {
        std::snprintf(
            buf, sizeof buf, "%s; bounds hit: %s",
            recovered ? "RECOVERED (back to nominal gait)" : "did not fall but not back to nominal",
            bounds.empty() ? "none" : bounds.c_str());
    }
    return buf;
}

SimResult runLipmWalk(const LipmSimParams& P) {
    SimResult res;
    const bool use_mpc = P.stepping == Stepping::kPreviewMpc;
    // The planner keeps the step bookkeeping (stance frame, step index, stage 1) either way; for
    // the MPC its timing is fixed to T_nom (Herdt's fixed step timing) and its landing replaced.
    sp::StepPlannerParams planner_params = P.planner;
    if (use_mpc) planner_params.adaptation.timing_adaptation_enabled = false;
    sp::DcmStepPlanner planner(planner_params);
    const double w = planner.omega();
    sp::PreviewMpc mpc(P.mpc, P.planner.nominal.limits, w);
    long mpc_iterations = 0;
    const double lp = P.planner.nominal.pelvis_width_m;
    const double dt = 1.0 / P.control_rate_hz;

    // Initial state: first stance foot at y = ±l_p/2, DCM and CoM on the nominal orbit.
    const stride::common::Side s0 = P.first_stance;
    const stride::common::Side s1 = stride::common::opposite(s0);
    const sp::NominalStep n0 = sp::computeNominalStep(P.planner.nominal, w, P.velocity_m_s, s0);
    const sp::NominalStep n1 = sp::computeNominalStep(P.planner.nominal, w, P.velocity_m_s, s1);
    Eigen::Vector2d stance(0.0, s0 == stride::common::Side::kLeft ? 0.5 * lp : -0.5 * lp);
    const Eigen::Vector2d b_start = n1.dcm_offset_m;  // offset at the end of the previous step
    sp::LipmState x;
    const Eigen::Vector2d c0 = periodicComOffset(n0, n1, b_start, n0.dcm_offset_m);
    x.com_m = stance + c0;
    x.com_velocity_m_s = w * ((stance + b_start) - x.com_m);  // ξ = x + ẋ/ω
    planner.reset(0.0, s0, stance, stance - n1.landing_m, 0.0, P.velocity_m_s);

    double push_start = P.push.enabled && P.push.start_step < 0 ? P.push.start_time_s : -1.0;
    if (P.push.enabled && P.push.start_step == 0) push_start = 0.0;
    res.push_start_time_s = push_start;
    const auto push_acc = [&](double t_mid) -> Eigen::Vector2d {
        if (push_start >= 0.0 && t_mid >= push_start && t_mid < push_start + P.push.duration_s)
            return P.push.force_n / P.mass_kg;
        return Eigen::Vector2d::Zero();
    };
    // Exact integration over [t0, t1] split at the push edges.
    const auto integrate = [&](double t0, double t1) {
        double t = t0;
        while (t < t1 - 1e-15) {
            double te = t1;
            if (push_start >= 0.0) {
                for (double edge : {push_start, push_start + P.push.duration_s})
                    if (edge > t + 1e-15 && edge < te) te = edge;
            }
            x = sp::integrateLipm(x, stance, w, te - t, push_acc(0.5 * (t + te)));
            t = te;
        }
    };

    StepRecord current;
    current.index = 0;
    current.stance = s0;
    current.stance_m = stance;
    current.nominal_duration_s = n0.duration_s;
    current.nominal_offset_m = n0.dcm_offset_m;
    bool after_push = !P.push.enabled;

    const int n_ticks = static_cast<int>(std::llround(P.duration_s * P.control_rate_hz));
    for (int k = 0; k < n_ticks; ++k) {
        const double t = k * dt;
        const Eigen::Vector2d xi = sp::dcm(x, w);
        if ((xi - stance).norm() > P.fall_dcm_distance_m || !xi.allFinite()) {
            res.fallen = true;
            res.fall_time_s = t;
            break;
        }
        const sp::StepPlan& plan = planner.update(t, xi, P.velocity_m_s);
        ++res.cycles;
        Eigen::Vector2d landing = plan.landing_world_m;
        if (use_mpc) {
            sp::PreviewMpcInput in;
            in.time_in_step_s = plan.time_in_step_s;
            in.step_duration_s = plan.nominal.duration_s;
            in.com_local.com_m = plan.stance.toLocal(x.com_m);
            in.com_local.com_velocity_m_s = x.com_velocity_m_s;  // heading 0 in the bench
            in.stance = plan.stance_foot;
            in.velocity_ref_m_s = P.velocity_m_s;
            in.pelvis_width_m = P.planner.nominal.pelvis_width_m;
            const sp::PreviewMpcResult& m = mpc.solve(in);
            res.qp_failures += m.status != math::QpStatus::kOptimal;
            mpc_iterations += m.qp_iterations;
            res.mpc_max_variables = std::max(res.mpc_max_variables, m.num_variables);
            res.mpc_max_inequalities = std::max(res.mpc_max_inequalities, m.num_inequalities);
            landing = plan.stance.toWorld(m.landing_local_m);
            // Bound flags of the MPC's landing (the adaptation's are not this controller's).
            const sp::StepLimits& L = P.planner.nominal.limits;
            const double ux = m.landing_local_m.x(), uy = std::abs(m.landing_local_m.y());
            auto& h = current.hits;
            h.length_at_bound |= std::abs(ux - L.step_length_min_m) < 1e-9 ||
                                 std::abs(ux - L.step_length_max_m) < 1e-9;
            h.width_at_min |= std::abs(uy - L.step_width_min_m) < 1e-9;
            h.width_at_max |= std::abs(uy - L.step_width_max_m) < 1e-9;
        } else {
            res.qp_failures += plan.adaptation.fallback_used;
        }
        current.last_adaptation = plan.adaptation;
        if (!use_mpc) {
            auto& h = current.hits;
            const auto& a = plan.adaptation;
            h.length_at_bound |= a.length_at_bound;
            h.width_at_min |= a.width_at_min;
            h.width_at_max |= a.width_at_max;
            h.duration_at_min |= a.duration_at_min;
            h.duration_at_max |= a.duration_at_max;
            h.duration_at_elapsed |= a.duration_at_elapsed;
            h.nominal_offset_met &= a.nominal_offset_met;
        }
        if (P.record_samples) {
            SimSample s;
            s.time_s = t;
            s.com_m = x.com_m;
            s.com_velocity_m_s = x.com_velocity_m_s;
            s.dcm_m = xi;
            s.stance_m = stance;
            s.stance = plan.stance_foot;
            s.swing_m = plan.swing.position_m;
            s.landing_target_m = landing;
            s.planned_step_duration_s = plan.adaptation.step_duration_s;
            s.push_force_n = push_acc(t) * P.mass_kg;
            res.samples.push_back(s);
        }
        const double t_next = t + dt;
        double t_cur = t;
        // Touchdown within this period (possibly several only if steps were shorter than dt).
        while (planner.touchdownDue(t_next)) {
            const double ttd = std::max(planner.plan().touchdown_time_s, t_cur);
            integrate(t_cur, ttd);
            t_cur = ttd;
            const Eigen::Vector2d landed = use_mpc ? landing : planner.plan().landing_world_m;
            current.duration_s = ttd - current.start_time_s;
            current.landing_local_m = planner.plan().stance.toLocal(landed);
            current.realised_offset_m = sp::dcm(x, w) - landed;  // world = heading frame here
            if (after_push) {
                const sp::StepAdaptationResult& a = current.hits;
                res.steps_length_at_bound += a.length_at_bound;
                res.steps_width_at_min += a.width_at_min;
                res.steps_width_at_max += a.width_at_max;
                res.steps_duration_at_min += a.duration_at_min;
                res.steps_duration_at_elapsed += a.duration_at_elapsed;
                res.steps_offset_missed += !a.nominal_offset_met;
            }
            res.steps.push_back(current);
            stance = landed;
            planner.switchSupport(ttd, landed);
            const sp::StepPlan& np = planner.plan();
            if (P.push.enabled && P.push.start_step == np.step_index) {
                push_start = ttd;
                res.push_start_time_s = ttd;
            }
            if (push_start >= 0.0 && ttd >= push_start) after_push = true;
            current = StepRecord{};
            current.index = np.step_index;
            current.stance = np.stance_foot;
            current.stance_m = stance;
            current.start_time_s = ttd;
            current.nominal_duration_s = np.nominal.duration_s;
            current.nominal_offset_m = np.nominal.dcm_offset_m;
            // Without a new QP solve the planned touchdown is the nominal one (> t_next).
            if (planner.touchdownDue(t_next)) break;
        }
        integrate(t_cur, t_next);
    }
    if (!res.fallen) {
        const Eigen::Vector2d xi = sp::dcm(x, w);
        if ((xi - stance).norm() > P.fall_dcm_distance_m) {
            res.fallen = true;
            res.fall_time_s = P.duration_s;
        }
    }
    res.mpc_mean_iterations = res.cycles > 0 ? double(mpc_iterations) / res.cycles : 0.0;
    if (!res.fallen && res.steps.size() >= 2) {
        bool ok = true;
        for (std::size_t i = res.steps.size() - 2; i < res.steps.size(); ++i) {
            const StepRecord& s = res.steps[i];
            const Eigen::Vector2d ref =
                P.reference_offsets_m.size() == 2
                    ? P.reference_offsets_m[s.stance == stride::common::Side::kLeft ? 0 : 1]
                    : s.nominal_offset_m;
            // Realised offset in the new stance frame equals the world offset (heading 0).
            ok = ok && (s.realised_offset_m - ref).cwiseAbs().maxCoeff() <=
                           P.recovered_offset_tolerance_m;
            ok = ok &&
                 std::abs(s.duration_s - s.nominal_duration_s) <= P.recovered_duration_tolerance_s;
        }
        res.recovered = ok;
    }
    return res;
}

}  // namespace stride::lipm_bench
