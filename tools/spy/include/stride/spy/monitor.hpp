#pragma once
// Per channel traffic statistics of an LCM bus: count, rate, inter-arrival jitter, bandwidth and
// the decoded type, over a sliding window (live view) and since the start (reports). No LCM here:
// the caller feeds receive timestamps and bytes, so it is testable without a network.

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "stride/lcmschema/schema.hpp"

namespace stride::spy {

struct ChannelRow {
    std::string channel;
    std::string type;             // "stride.imu_t", "?0x<fingerprint>" when not in the schema
    int64_t count = 0;            // messages (since start, or in the window)
    double rate_hz = 0.0;         // (n - 1) / (last - first arrival)
    double period_mean_ms = 0.0;  // inter-arrival time
    double period_std_ms = 0.0;   // period jitter: standard deviation of the inter-arrival time
    double period_max_ms = 0.0;   //               and its maximum
    double bytes_per_s = 0.0;
    int64_t last_size = 0;  // bytes of the last message
    double age_s = 0.0;     // since the last message
};

class ChannelMonitor {
  public:
    // `window_s`: span of the sliding window of the live view.
    ChannelMonitor(const lcmschema::Schema* schema, double window_s);

    void onMessage(const std::string& channel, int64_t recv_utime, const void* data,
                   std::size_t len);

    // Live view: statistics over the messages of the last window_s before now_utime; channels
    // silent for longer than the window are listed with count 0.
    std::vector<ChannelRow> windowRows(int64_t now_utime) const;
    // Report: statistics over every message since the start.
    std::vector<ChannelRow> totalRows(int64_t now_utime) const;

    // Last message received on a channel (empty when none).
    const std::vector<uint8_t>& lastMessage(const std::string& channel) const;
    int64_t lastReceiveUtime(const std::string& channel) const;

  private:
    struct Arrival {
        int64_t utime;
        int64_t bytes;
    };
    struct Channel {
        std::string type;
        uint64_t fingerprint = 0;
        std::deque<Arrival> window;
        // Since the start; inter-arrival moments by Welford's method.
        int64_t count = 0;
        int64_t bytes = 0;
        int64_t first_utime = 0, last_utime = 0;
        double mean_dt_us = 0.0, m2_dt = 0.0, max_dt_us = 0.0;
        std::vector<uint8_t> last;
    };
    std::string typeName(const void* data, std::size_t len, uint64_t& fp) const;
    ChannelRow makeRow(const std::string& name, const Channel& c, int64_t now) const;

    const lcmschema::Schema* schema_;
    int64_t window_us_;
    std::map<std::string, Channel> channels_;
};

}  // namespace stride::spy
