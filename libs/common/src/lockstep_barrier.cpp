#include "stride/common/lockstep_barrier.hpp"

namespace stride::common {

void LockstepBarrier::onReport(const std::string& name, int64_t next_due_us, int64_t wall_us) {
    auto& p = parts_[name];
    p.next_due_us = next_due_us;
    p.last_report_wall_us = wall_us;
}

bool LockstepBarrier::mayAdvance(int64_t t_us) const {
    for (const auto& [name, p] : parts_) {
        if (p.next_due_us <= t_us) return false;
    }
    return true;
}

std::vector<std::string> LockstepBarrier::waitingFor(int64_t t_us) const {
    std::vector<std::string> out;
    for (const auto& [name, p] : parts_) {
        if (p.next_due_us <= t_us) out.push_back(name);
    }
    return out;
}

std::vector<std::string> LockstepBarrier::dropStale(int64_t t_us, int64_t waiting_since_wall_us,
                                                    int64_t wall_us) {
    std::vector<std::string> dropped;
    const auto limit = static_cast<int64_t>(params_.drop_after_s * 1e6);
    if (wall_us - waiting_since_wall_us <= limit) return dropped;
    for (auto it = parts_.begin(); it != parts_.end();) {
        if (it->second.next_due_us <= t_us && wall_us - it->second.last_report_wall_us > limit) {
            dropped.push_back(it->first);
            it = parts_.erase(it);
        } else {
            ++it;
        }
    }
    return dropped;
}

std::vector<std::string> LockstepBarrier::names() const {
    std::vector<std::string> out;
    for (const auto& [name, p] : parts_) out.push_back(name);
    return out;
}

}  // namespace stride::common
