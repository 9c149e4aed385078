#pragma once
// Reads an .lcmlog for integration tests: events per channel, typed decoding, rates from utime.

#include <lcm/lcm-cpp.hpp>

#include "stride/lcmtypes/checked.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::testing {

struct LogEvent {
    int64_t log_timestamp_us = 0;  // receive time (wall)
    std::vector<uint8_t> data;
};

class LogReader {
  public:
    explicit LogReader(const std::string& path) {
        lcm::LogFile log(path, "r");
        if (!log.good()) throw std::runtime_error(path + ": cannot open log");
        while (const lcm::LogEvent* e = log.readNextEvent()) {
            LogEvent ev;
            ev.log_timestamp_us = e->timestamp;
            const auto* p = static_cast<const uint8_t*>(e->data);
            ev.data.assign(p, p + e->datalen);
            channels_[e->channel].push_back(std::move(ev));
        }
    }

    const std::vector<LogEvent>& events(const std::string& channel) const {
        static const std::vector<LogEvent> none;
        auto it = channels_.find(channel);
        return it == channels_.end() ? none : it->second;
    }
    std::size_t count(const std::string& channel) const { return events(channel).size(); }
    std::vector<std::string> channels() const {
        std::vector<std::string> out;
        for (const auto& [k, v] : channels_) out.push_back(k);
        return out;
    }

    // The channel's messages that pass the structural and number check every process applies
    // (stride::lcmtypes::safeDecode); the others (a fuzz test's bad input) are left out and
    // counted in skipped(channel).
    template <typename Msg>
    std::vector<Msg> decode(const std::string& channel) const {
        std::vector<Msg> out;
        int64_t skipped = 0;
        for (const auto& e : events(channel)) {
            Msg m;
            if (!lcmtypes::safeDecode(e.data.data(), e.data.size(), m).ok()) {
                ++skipped;
                continue;
            }
            out.push_back(std::move(m));
        }
        skipped_[channel] = skipped;
        return out;
    }
    // Messages of `channel` the last decode() of it left out.
    int64_t skipped(const std::string& channel) const {
        auto it = skipped_.find(channel);
        return it == skipped_.end() ? 0 : it->second;
    }

    // Message rate from the messages' own utime (simulated time in lockstep runs), over
    // [t0, t1] of that clock.
    template <typename Msg>
    double rateHz(const std::string& channel, int64_t t0_us, int64_t t1_us) const {
        int64_t n = 0;
        for (const auto& m : decode<Msg>(channel)) {
            if (m.utime >= t0_us && m.utime < t1_us) ++n;
        }
        return 1e6 * static_cast<double>(n) / static_cast<double>(t1_us - t0_us);
    }

  private:
    std::map<std::string, std::vector<LogEvent>> channels_;
    mutable std::map<std::string, int64_t> skipped_;
};

}  // namespace stride::testing
