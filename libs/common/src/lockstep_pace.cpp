#include "stride/common/lockstep_pace.hpp"

namespace stride::common {

int64_t LockstepPace::wakeAtUs(int64_t t_sim_us, int64_t wall_us) {
    if (factor_ <= 0.0) return -1;
    const int64_t due =
        wall0_us_ + static_cast<int64_t>(static_cast<double>(t_sim_us - sim0_us_) / factor_);
    if (wall0_us_ < 0 || wall_us - due > kMaxLagUs) {
        wall0_us_ = wall_us;
        sim0_us_ = t_sim_us;
        return -1;
    }
    return due <= wall_us ? -1 : due;
}

double RealTimeFactorMeter::update(int64_t wall_us, double sim_s) {
    if (wall_start_us_ < 0) {
        wall_start_us_ = wall_us;
        sim_start_s_ = sim_s;
    } else if (wall_us - wall_start_us_ >= 1000000) {
        factor_ = (sim_s - sim_start_s_) / (1e-6 * static_cast<double>(wall_us - wall_start_us_));
        wall_start_us_ = wall_us;
        sim_start_s_ = sim_s;
    }
    return factor_;
}

}  // namespace stride::common
