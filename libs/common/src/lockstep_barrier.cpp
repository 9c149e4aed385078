#include "stride/common/lockstep_barrier.hpp"

namespace stride::common {

void LockstepBarrier::onReport(const std::string& name, int64_t next_due_us, int64_t wall_us,
                               int64_t period_us) {
    auto& p = parts_[name];
    p.next_due_us = next_due_us;
    p.last_report_wall_us = wall_us;
    if (period_us > 0) p.period_us = period_us;
}

std::string LockstepBarrier::checkReport(const std::string& name, int64_t utime_us,
                                         int64_t next_due_us, int64_t period_us,
                                         int64_t t_us) const {
    if (name.empty()) return "no_sender";
    if (period_us <= 0 || period_us > kMaxPeriodUs) return "range";
    auto it = parts_.find(name);
    // A respawned participant keeps its name and period; another period is another sender.
    if (it != parts_.end() && it->second.period_us > 0 && it->second.period_us != period_us)
        return "not_answer";
    if (utime_us == -1 && next_due_us == -1) return "";
    if (utime_us < 0 || utime_us > t_us) return "not_answer";
    if (next_due_us <= utime_us || next_due_us - utime_us > period_us) return "not_answer";
    return "";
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

std::vector<std::string> LockstepBarrier::missing(const std::vector<std::string>& expected) const {
    std::vector<std::string> out;
    for (const auto& name : expected)
        if (!has(name)) out.push_back(name);
    return out;
}

}  // namespace stride::common
