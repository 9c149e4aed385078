#include "stride/common/loop_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace stride::common {

LoopStats::LoopStats(int64_t period_us) : period_us_(period_us) {
    jitter_us_.reserve(4096);
    compute_us_.reserve(4096);
}

void LoopStats::recordTick(int64_t deadline_us, int64_t start_us, int64_t end_us) {
    ++ticks_;
    jitter_us_.push_back(static_cast<double>(std::llabs(start_us - deadline_us)));
    compute_us_.push_back(static_cast<double>(end_us - start_us));
}

double percentile(std::vector<double>& v, double pct) {
    if (v.empty()) return 0.0;
    const double rank = std::ceil(pct / 100.0 * static_cast<double>(v.size()));
    const std::size_t idx =
        static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(idx), v.end());
    return v[idx];
}

LoopWindowReport LoopStats::takeWindow(int64_t window_duration_us) {
    LoopWindowReport r;
    r.ticks_in_window = static_cast<int64_t>(compute_us_.size());
    if (window_duration_us > 0) {
        r.rate_achieved_hz =
            1e6 * static_cast<double>(r.ticks_in_window) / static_cast<double>(window_duration_us);
    }
    if (!compute_us_.empty()) {
        r.compute_mean_us = std::accumulate(compute_us_.begin(), compute_us_.end(), 0.0) /
                            static_cast<double>(compute_us_.size());
        r.compute_max_us = *std::max_element(compute_us_.begin(), compute_us_.end());
        r.jitter_max_us = *std::max_element(jitter_us_.begin(), jitter_us_.end());
        r.compute_p99_us = percentile(compute_us_, 99);
        r.jitter_p50_us = percentile(jitter_us_, 50);
        r.jitter_p99_us = percentile(jitter_us_, 99);
        r.compute_fraction = r.compute_p99_us / static_cast<double>(period_us_);
    }
    jitter_us_.clear();
    compute_us_.clear();
    return r;
}

}  // namespace stride::common
