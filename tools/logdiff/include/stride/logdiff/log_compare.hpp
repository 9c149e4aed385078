#pragma once
// Comparison of two logs channel by channel, message by message (stride-logdiff and the
// determinism tests). Pure bookkeeping on encoded payloads; reading files is the caller's.
//
// Messages are matched by their time stamp, utime (the first field of every stride type: bytes
// 8..15 after the 8-byte fingerprint, big-endian), not by position: lcm-logger 1.3.1 can lose a
// datagram now and then, and one lost message must not shift every later comparison. Equal
// utimes on one channel (several senders) are matched in log order. Only the span both logs cover
// is compared (a group shuts down on the wall clock after its scenario, so one log runs longer).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace stride::logdiff {

using Payload = std::vector<uint8_t>;

// The payload's utime (bytes 8..15); -1 when it is shorter than 16 bytes.
int64_t payloadUtime(const Payload& p);

struct ChannelComparison {
    std::string channel;
    std::size_t in_a = 0, in_b = 0;      // messages of the channel in each log
    int64_t begin_us = 0, end_us = -1;   // the utime span both logs cover
    std::size_t compared = 0;            // matched pairs in the span
    std::size_t differing = 0;           // of those, not byte-identical
    std::size_t only_a = 0, only_b = 0;  // in the span, without a partner
    int64_t first_difference_us = -1;    // utime of the first differing pair
    double spanS() const { return end_us >= begin_us ? 1e-6 * (end_us - begin_us) : 0.0; }
    bool identical() const { return compared > 0 && differing == 0; }
};

// Compares one channel's payloads of log a and log b (each in log order).
ChannelComparison compareChannel(const std::string& channel, const std::vector<Payload>& a,
                                 const std::vector<Payload>& b);

// "CHANNEL: N compared over S s, D differ, X only in a, Y only in b" (one line, no newline).
std::string describe(const ChannelComparison& c);

}  // namespace stride::logdiff
