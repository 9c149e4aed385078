#include "stride/spy/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "stride/lcmschema/codec.hpp"

namespace stride::spy {

ChannelMonitor::ChannelMonitor(const lcmschema::Schema* schema, double window_s)
    : schema_(schema), window_us_(static_cast<int64_t>(window_s * 1e6)) {}

std::string ChannelMonitor::typeName(const void* data, std::size_t len, uint64_t& fp) const {
    if (len < 8) {
        fp = 0;
        return "?short";
    }
    fp = lcmschema::readFingerprint(data, len);
    if (schema_ != nullptr) {
        if (const auto* t = schema_->findByFingerprint(fp)) return t->fullName();
    }
    char buf[24];
    std::snprintf(buf, sizeof buf, "?0x%016llx", static_cast<unsigned long long>(fp));
    return buf;
}

void ChannelMonitor::onMessage(const std::string& channel, int64_t recv_utime, const void* data,
                               std::size_t len) {
    Channel& c = channels_[channel];
    uint64_t fp = 0;
    if (len >= 8) fp = lcmschema::readFingerprint(data, len);
    if (c.count == 0 || fp != c.fingerprint) c.type = typeName(data, len, c.fingerprint);
    if (c.count == 0) {
        c.first_utime = recv_utime;
    } else {
        const auto dt = static_cast<double>(recv_utime - c.last_utime);
        const auto n = static_cast<double>(c.count);  // number of intervals after this one
        const double delta = dt - c.mean_dt_us;
        c.mean_dt_us += delta / n;
        c.m2_dt += delta * (dt - c.mean_dt_us);
        c.max_dt_us = std::max(c.max_dt_us, dt);
    }
    ++c.count;
    c.bytes += static_cast<int64_t>(len);
    c.last_utime = recv_utime;
    c.window.push_back({recv_utime, static_cast<int64_t>(len)});
    while (!c.window.empty() && c.window.front().utime < recv_utime - window_us_)
        c.window.pop_front();
    const auto* p = static_cast<const uint8_t*>(data);
    c.last.assign(p, p + len);
}

ChannelRow ChannelMonitor::makeRow(const std::string& name, const Channel& c, int64_t now) const {
    ChannelRow r;
    r.channel = name;
    r.type = c.type;
    r.last_size = static_cast<int64_t>(c.last.size());
    r.age_s = static_cast<double>(now - c.last_utime) * 1e-6;
    return r;
}

std::vector<ChannelRow> ChannelMonitor::totalRows(int64_t now_utime) const {
    std::vector<ChannelRow> rows;
    for (const auto& [name, c] : channels_) {
        ChannelRow r = makeRow(name, c, now_utime);
        r.count = c.count;
        const double span_s = static_cast<double>(c.last_utime - c.first_utime) * 1e-6;
        if (c.count >= 2 && span_s > 0) {
            r.rate_hz = static_cast<double>(c.count - 1) / span_s;
            r.bytes_per_s = static_cast<double>(c.bytes) * r.rate_hz / static_cast<double>(c.count);
            r.period_mean_ms = c.mean_dt_us * 1e-3;
            r.period_std_ms =
                c.count >= 3 ? std::sqrt(c.m2_dt / static_cast<double>(c.count - 2)) * 1e-3 : 0.0;
            r.period_max_ms = c.max_dt_us * 1e-3;
        }
        rows.push_back(r);
    }
    return rows;
}

std::vector<ChannelRow> ChannelMonitor::windowRows(int64_t now_utime) const {
    std::vector<ChannelRow> rows;
    for (const auto& [name, c] : channels_) {
        ChannelRow r = makeRow(name, c, now_utime);
        std::vector<Arrival> w;
        for (const Arrival& a : c.window)
            if (a.utime >= now_utime - window_us_) w.push_back(a);
        r.count = static_cast<int64_t>(w.size());
        if (w.size() >= 2) {
            const double span_s = static_cast<double>(w.back().utime - w.front().utime) * 1e-6;
            if (span_s > 0) {
                r.rate_hz = static_cast<double>(w.size() - 1) / span_s;
                int64_t bytes = 0;
                for (const Arrival& a : w) bytes += a.bytes;
                r.bytes_per_s =
                    static_cast<double>(bytes) * r.rate_hz / static_cast<double>(w.size());
            }
            double sum = 0, sum2 = 0, mx = 0;
            for (std::size_t i = 1; i < w.size(); ++i) {
                const auto dt = static_cast<double>(w[i].utime - w[i - 1].utime) * 1e-3;
                sum += dt;
                sum2 += dt * dt;
                mx = std::max(mx, dt);
            }
            const auto n = static_cast<double>(w.size() - 1);
            r.period_mean_ms = sum / n;
            r.period_std_ms =
                n >= 2 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0.0;
            r.period_max_ms = mx;
        }
        rows.push_back(r);
    }
    return rows;
}

const std::vector<uint8_t>& ChannelMonitor::lastMessage(const std::string& channel) const {
    static const std::vector<uint8_t> none;
    auto it = channels_.find(channel);
    return it == channels_.end() ? none : it->second.last;
}

int64_t ChannelMonitor::lastReceiveUtime(const std::string& channel) const {
    auto it = channels_.find(channel);
    return it == channels_.end() ? 0 : it->second.last_utime;
}

}  // namespace stride::spy
