#pragma once
// Timing statistics of a fixed-rate loop over a reporting window: achieved rate, start jitter
// (actual start minus deadline), compute time, overruns. Pure bookkeeping: the caller supplies
// every time stamp, so the same code serves the wall clock and the simulator clock.

#include <cstdint>
#include <vector>

namespace stride::common {

struct LoopWindowReport {
    double rate_achieved_hz = 0;
    double jitter_p50_us = 0;
    double jitter_p99_us = 0;
    double jitter_max_us = 0;
    double compute_mean_us = 0;
    double compute_p99_us = 0;
    double compute_max_us = 0;
    double compute_fraction = 0;  // p99 compute / period
    int64_t ticks_in_window = 0;
};

class LoopStats {
  public:
    explicit LoopStats(int64_t period_us);

    // One tick: its deadline, when it actually started and when its work finished (all µs).
    void recordTick(int64_t deadline_us, int64_t start_us, int64_t end_us);
    void recordOverrun() { ++overruns_; }

    // Statistics over the ticks since the previous call (window), then starts a new window.
    // `window_duration_us` is the time the window covered in the loop's own clock.
    LoopWindowReport takeWindow(int64_t window_duration_us);

    int64_t ticks() const { return ticks_; }
    int64_t overruns() const { return overruns_; }
    int64_t periodUs() const { return period_us_; }

  private:
    int64_t period_us_;
    int64_t ticks_ = 0;
    int64_t overruns_ = 0;
    std::vector<double> jitter_us_;
    std::vector<double> compute_us_;
};

// Percentile (0..100) of a sample set by nearest rank; 0 for an empty set. Reorders `v`.
double percentile(std::vector<double>& v, double pct);

// First multiple of `period` strictly after `t`: the tick grid all processes share, so a
// 200 Hz loop ticks at the same simulated instants in every run.
inline int64_t nextGridTime(int64_t t, int64_t period) {
    const int64_t k = t >= 0 ? t / period + 1 : -((-t) / period);
    return k * period;
}

}  // namespace stride::common
