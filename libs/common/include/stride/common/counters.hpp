#pragma once
// Named event counters ("IMU/undecodable", "JOINT_CMD/nan", ...) for PROC_STATUS.

#include <cstdint>
#include <map>
#include <string>

namespace stride::common {

class Counters {
  public:
    void increment(const std::string& name, int64_t by = 1) { counts_[name] += by; }
    int64_t get(const std::string& name) const {
        auto it = counts_.find(name);
        return it == counts_.end() ? 0 : it->second;
    }
    int64_t total() const {
        int64_t t = 0;
        for (const auto& [k, v] : counts_) t += v;
        return t;
    }
    const std::map<std::string, int64_t>& all() const { return counts_; }

  private:
    std::map<std::string, int64_t> counts_;
};

}  // namespace stride::common
