// Scenarios S6 and S7 (step-timing paper Fig. 2–4) on the point-foot LIPM.
#pragma once

#include <string>
#include <vector>

#include "stride/lipm_bench/simulation.hpp"

namespace stride::lipm_bench {

/// S6: walk at 1 m/s from a left-stance step at t = 0 (T_nom = 0.35 s, so t = 1.4 s is the
/// start of the fifth step, a left stance), push `force_n` to the right for 0.1 s at 1.4 s.
LipmSimParams s6Params(double force_n = 325.0, double control_rate_hz = 200.0);

struct S6Result {
    SimResult adaptive;  ///< step location + timing adaptation (Fig. 2b)
    SimResult fixed;     ///< T fixed to T_nom, only the location adapts (Fig. 2a)
};
S6Result runS6(const LipmSimParams& base);

struct S7Params {
    LipmSimParams base;            ///< stepping in place (v = 0, T_nom = 0.5 s)
    double angle_min_deg = -90.0;  ///< θ from the walking direction, counter-clockwise
    double angle_max_deg = 90.0;
    double angle_step_deg = 15.0;
    double force_tolerance_n = 1.0;  ///< bisection stops at this bracket width
    double force_upper_n = 5000.0;   ///< initial upper bracket
    int push_step = 2;               ///< push at the start of step 2 (left stance)
    double settle_time_s = 5.0;      ///< simulated time after the push
};
S7Params s7Params(double control_rate_hz = 200.0);

struct S7Row {
    double angle_deg = 0.0;
    double max_force_adaptive_n = 0.0;
    double max_force_fixed_n = 0.0;
    double max_force_mpc_n = 0.0;
};

/// The three controllers of the S7 table: the step-timing paper's adaptation, the same QP with the
/// timing fixed, and the preview MPC of its reference [13] (the baseline of its Fig. 4).
enum class S7Controller { kAdaptive, kFixedTiming, kPreviewMpc };

/// The realised DCM offsets (left stance, right stance) of the last two steps of an undisturbed
/// walk with `base` (what "back to the gait" means for a controller that does not aim at b_nom).
std::vector<Eigen::Vector2d> undisturbedOffsets(const LipmSimParams& base);

/// Largest force (bisection, within tolerance) of a 0.1 s push in direction θ at the start of a
/// left-stance step that the gait recovers from (not fallen and back to its undisturbed gait:
/// b_nom for the QP, the MPC's own limit cycle for the MPC).
double maxRecoverablePush(const S7Params& params, double angle_rad, S7Controller controller);
std::vector<S7Row> runS7(const S7Params& params);

std::string formatS6Steps(const SimResult& r, const std::string& title);
std::string formatS7Table(const std::vector<S7Row>& rows);

}  // namespace stride::lipm_bench
