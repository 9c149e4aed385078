#include "stride/logdiff/log_compare.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace stride::logdiff {

int64_t payloadUtime(const Payload& p) {
    if (p.size() < 16) return -1;
    uint64_t t = 0;
    for (std::size_t k = 8; k < 16; ++k) t = (t << 8) | p[k];
    return static_cast<int64_t>(t);
}

ChannelComparison compareChannel(const std::string& channel, const std::vector<Payload>& a,
                                 const std::vector<Payload>& b) {
    ChannelComparison c;
    c.channel = channel;
    c.in_a = a.size();
    c.in_b = b.size();
    if (a.empty() || b.empty()) return c;
    const auto span = [](const std::vector<Payload>& v) {
        int64_t lo = INT64_MAX, hi = INT64_MIN;
        for (const auto& p : v) {
            const int64_t t = payloadUtime(p);
            lo = std::min(lo, t);
            hi = std::max(hi, t);
        }
        return std::pair{lo, hi};
    };
    const auto [a0, a1] = span(a);
    const auto [b0, b1] = span(b);
    c.begin_us = std::max(a0, b0);
    c.end_us = std::min(a1, b1);
    // utime -> b's payloads with it, in log order; a's k-th message of a utime meets b's k-th.
    std::map<int64_t, std::vector<const Payload*>> by_time;
    for (const auto& p : b) {
        const int64_t t = payloadUtime(p);
        if (t >= c.begin_us && t <= c.end_us) by_time[t].push_back(&p);
    }
    std::map<int64_t, std::size_t> used;
    for (const auto& p : a) {
        const int64_t t = payloadUtime(p);
        if (t < c.begin_us || t > c.end_us) continue;
        auto it = by_time.find(t);
        std::size_t& k = used[t];
        if (it == by_time.end() || k >= it->second.size()) {
            ++c.only_a;
            continue;
        }
        ++c.compared;
        if (*it->second[k] != p) {
            if (c.differing == 0) c.first_difference_us = t;
            ++c.differing;
        }
        ++k;
    }
    for (const auto& [t, list] : by_time) {
        const auto u = used.find(t);
        c.only_b += list.size() - (u == used.end() ? 0 : std::min(u->second, list.size()));
    }
    return c;
}

std::string describe(const ChannelComparison& c) {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "%s: %zu compared over %.3f s, %zu differ%s, %zu only in a, %zu only in b "
        "(a %zu, b %zu messages)",
        c.channel.c_str(), c.compared, c.spanS(), c.differing,
        c.differing > 0
            ? (" (first at t=" + std::to_string(c.first_difference_us * 1e-6) + " s)").c_str()
            : "",
        c.only_a, c.only_b, c.in_a, c.in_b);
    return buf;
}

}  // namespace stride::logdiff
