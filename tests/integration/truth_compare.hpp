#pragma once
// Comparisons of the estimator's EST_STATE with the simulator's SIM_TRUTH at the same instant
// (lockstep: EST_STATE.utime is a SIM_TRUTH.utime), shared by the estimation and walking tests.

#include <stride/est_state_t.hpp>
#include <stride/sim_truth_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "log_reader.hpp"

namespace stride::testing {

inline std::map<int64_t, stride::sim_truth_t> truthByTime(const LogReader& log) {
    std::map<int64_t, stride::sim_truth_t> m;
    for (auto& t : log.decode<stride::sim_truth_t>("SIM_TRUTH")) m[t.utime] = t;
    return m;
}

struct ComError {
    double rms_m = 0, max_m = 0;
    std::size_t n = 0;
};

// CoM relative to the estimated support foot's sole, in the frame yawed with the trunk (fused yaw
// psi = 2 atan2(qz, qw)), estimate vs truth over [t0, t1] s.
inline ComError comErrorVsTruth(const std::vector<stride::est_state_t>& est,
                                const std::map<int64_t, stride::sim_truth_t>& truth, double t0_s,
                                double t1_s) {
    ComError r;
    double sum2 = 0;
    for (const auto& e : est) {
        if (e.utime < t0_s * 1e6 || e.utime > t1_s * 1e6) continue;
        auto it = truth.find(e.utime);
        if (it == truth.end()) continue;
        const auto& t = it->second;
        const int s = e.support_foot;
        double d[3];
        for (int i = 0; i < 3; ++i) d[i] = t.com_pos_m[i] - t.foot_pos_m[s][i];
        const double psi = 2 * std::atan2(t.base_quat_wxyz[3], t.base_quat_wxyz[0]);
        const double c = std::cos(psi), sn = std::sin(psi);
        const double x = c * d[0] + sn * d[1], y = -sn * d[0] + c * d[1];
        const double err =
            std::hypot(x - e.com_pos_m[0], y - e.com_pos_m[1], d[2] - e.com_pos_m[2]);
        r.max_m = std::max(r.max_m, err);
        sum2 += err * err;
        ++r.n;
    }
    if (r.n) r.rms_m = std::sqrt(sum2 / r.n);
    return r;
}

}  // namespace stride::testing
