#pragma once
// The lockstep clock master's pace against the wall clock (processes/sim): simulated time at most
// max_real_time_factor × wall time (1.0 for an operator at the wheel: teleop's seconds are the
// robot's), and the real-time factor SIM_CLOCK reports. Pure bookkeeping; the caller supplies
// wall time and does the waiting.

#include <cstdint>

namespace stride::common {

class LockstepPace {
  public:
    /// A run behind its pace by more than this (load, a pause) restarts the reference instead of
    /// catching up at full speed.
    static constexpr int64_t kMaxLagUs = 100000;

    /// max_real_time_factor <= 0: no pace (as fast as the group runs).
    explicit LockstepPace(double max_real_time_factor) : factor_(max_real_time_factor) {}

    /// The wall time (µs) at which simulated time t_sim_us may be published, or -1 when it may
    /// be now. The first call, and one that finds the run more than kMaxLagUs behind, take
    /// (t_sim_us, wall_us) as the new reference.
    int64_t wakeAtUs(int64_t t_sim_us, int64_t wall_us);

  private:
    double factor_;
    int64_t wall0_us_ = -1;  // the reference: wall and simulated time
    int64_t sim0_us_ = 0;
};

/// Simulated seconds per wall second, measured over windows of at least one wall second.
class RealTimeFactorMeter {
  public:
    /// The factor of the last full window (0 until one has passed) after the sample
    /// (wall_us, sim_s); the first sample starts the first window.
    double update(int64_t wall_us, double sim_s);

  private:
    int64_t wall_start_us_ = -1;
    double sim_start_s_ = 0.0;
    double factor_ = 0.0;
};

}  // namespace stride::common
