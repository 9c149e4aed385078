// stride-spy: terminal spy of a live LCM bus. Table of channels (count, rate, period jitter,
// bandwidth, decoded type), optionally the last message of one channel with every field.
#include <sys/time.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <sstream>

#include "stride/launcher/netns.hpp"
#include "stride/lcmschema/codec.hpp"
#include "stride/lcmschema/schema.hpp"
#include "stride/spy/monitor.hpp"

namespace {

using stride::lcmschema::jsonString;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
    g_stop = 1;
}

int64_t nowUtime() {
    timeval tv{};
    gettimeofday(&tv, nullptr);  // the clock of LCM's receive timestamps
    return static_cast<int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

std::string jsonNumber(double x) {
    if (!std::isfinite(x)) return "null";
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", x);
    return b;
}

class Spy {
  public:
    Spy(const stride::lcmschema::Schema* schema, double window_s) : monitor_(schema, window_s) {}
    void onRaw(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
        monitor_.onMessage(channel, rbuf->recv_utime, rbuf->data, rbuf->data_size);
    }
    stride::spy::ChannelMonitor monitor_;
};

std::string table(const std::vector<stride::spy::ChannelRow>& rows) {
    std::ostringstream o;
    char line[512];
    std::snprintf(line, sizeof line, "%-22s %-24s %9s %9s %9s %9s %11s %7s\n", "channel", "type",
                  "count", "rate_hz", "jit_ms", "max_ms", "bytes/s", "age_s");
    o << line;
    for (const auto& r : rows) {
        std::snprintf(line, sizeof line, "%-22s %-24s %9lld %9.2f %9.3f %9.2f %11.0f %7.1f\n",
                      r.channel.c_str(), r.type.c_str(), static_cast<long long>(r.count), r.rate_hz,
                      r.period_std_ms, r.period_max_ms, r.bytes_per_s, r.age_s);
        o << line;
    }
    if (rows.empty()) o << "(no messages yet)\n";
    return o.str();
}

std::string rowsJson(const std::vector<stride::spy::ChannelRow>& rows) {
    std::ostringstream o;
    o << "[";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        o << (i ? "," : "") << "\n  {\"channel\": " << jsonString(r.channel)
          << ", \"type\": " << jsonString(r.type) << ", \"count\": " << r.count
          << ", \"rate_hz\": " << jsonNumber(r.rate_hz)
          << ", \"period_mean_ms\": " << jsonNumber(r.period_mean_ms)
          << ", \"period_std_ms\": " << jsonNumber(r.period_std_ms)
          << ", \"period_max_ms\": " << jsonNumber(r.period_max_ms)
          << ", \"bytes_per_s\": " << jsonNumber(r.bytes_per_s)
          << ", \"last_size\": " << r.last_size << ", \"age_s\": " << jsonNumber(r.age_s) << "}";
    }
    o << "\n]";
    return o.str();
}

// The last message of `channel`, decoded: text lines or a JSON object.
std::string lastMessage(const stride::spy::ChannelMonitor& m, const std::string& channel,
                        const stride::lcmschema::Schema& schema, bool json) {
    const auto& data = m.lastMessage(channel);
    std::ostringstream o;
    if (data.empty()) {
        if (json) return "{\"channel\": " + jsonString(channel) + ", \"received\": false}";
        return "channel " + channel + ": no message received\n";
    }
    try {
        const auto d = stride::lcmschema::decode(schema, data.data(), data.size());
        if (json) {
            o << "{\"channel\": " << jsonString(channel)
              << ", \"received\": true, \"type\": " << jsonString(d.type->fullName())
              << ", \"fields\": {";
            for (std::size_t i = 0; i < d.fields.size(); ++i) {
                const auto& f = d.fields[i];
                o << (i ? ", " : "") << jsonString(f.name) << ": ";
                if (std::holds_alternative<std::string>(f.value)) {
                    o << jsonString(std::get<std::string>(f.value));
                } else if (std::holds_alternative<double>(f.value) &&
                           !std::isfinite(std::get<double>(f.value))) {
                    o << jsonString(stride::lcmschema::formatValue(f));
                } else {
                    o << stride::lcmschema::formatValue(f);
                }
            }
            o << "}}";
        } else {
            o << channel << " (" << d.type->fullName() << ", " << data.size() << " bytes):\n";
            std::size_t w = 0;
            for (const auto& f : d.fields) w = std::max(w, f.name.size());
            for (const auto& f : d.fields) {
                o << "  " << f.name << std::string(w - f.name.size(), ' ') << "  "
                  << stride::lcmschema::formatValue(f) << "\n";
            }
        }
    } catch (const stride::lcmschema::DecodeError& e) {
        if (json)
            return "{\"channel\": " + jsonString(channel) +
                   ", \"received\": true, \"error\": " + jsonString(e.what()) + "}";
        o << channel << ": " << data.size() << " bytes, cannot decode: " << e.what() << "\n";
    }
    return o.str();
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Live LCM channel spy: rate, period jitter, bandwidth and decoded type of every "
        "channel; the last message of one channel with every field."};
    std::string url, channels = ".*", channel, schema_dir;
    bool once = false, json = false;
    double duration = 0.0, window = 2.0, refresh = 0.5;
    app.add_option("-u,--url", url,
                   "LCM URL (default: env LCM_DEFAULT_URL, else LCM's default "
                   "udpm://239.255.76.67:7667?ttl=0)");
    app.add_option("--channels", channels, "regex of the channels to watch")->capture_default_str();
    app.add_option("-c,--channel", channel, "also print the last decoded message of this channel");
    app.add_flag("--once", once,
                 "listen for --duration seconds, print one report over all of it and exit");
    app.add_option("-d,--duration", duration,
                   "seconds to listen (--once: default 2; live view: 0 = until Ctrl-C)");
    app.add_option("-w,--window", window, "live view: statistics window, seconds")
        ->capture_default_str();
    app.add_option("--refresh", refresh, "live view: refresh period, seconds")
        ->capture_default_str();
    app.add_flag("--json", json, "machine-readable JSON output");
    app.add_option("--schema-dir", schema_dir,
                   "folder of the .lcm files (default: env STRIDE_LCM_SCHEMA_DIR, else the "
                   "project's lcmtypes/)");
    CLI11_PARSE(app, argc, argv);
    if (once && duration <= 0) duration = 2.0;
    if (window <= 0 || refresh <= 0 || duration < 0) {
        std::cerr << "stride-spy: --window, --refresh must be > 0 and --duration >= 0\n";
        return 2;
    }

    stride::lcmschema::Schema schema;
    try {
        schema = stride::lcmschema::Schema::loadDefault(schema_dir);
    } catch (const std::exception& e) {
        std::cerr << "stride-spy: " << e.what() << " (types are shown as fingerprints)\n";
    }
    const char* env_url = std::getenv("LCM_DEFAULT_URL");
    const std::string eff_url = !url.empty() ? url : (env_url && *env_url ? env_url : "udpm://");
    if (eff_url.rfind("udpm://", 0) == 0 && !stride::launcher::hasMulticastRoute())
        std::cerr << "stride-spy: warning: no multicast route in this network namespace; a group "
                     "started by stride-launch runs in its own namespace: use "
                     "`tools/stride spy [RUN_DIR] ...`\n";
    lcm::LCM lc(url);
    if (!lc.good()) {
        std::cerr << "stride-spy: cannot open LCM" << (url.empty() ? "" : " URL " + url)
                  << "; check the multicast route (ip route show 224.0.0.0/4) or run inside "
                     "tools/netns/stride-netns / the launcher's namespace\n";
        return 1;
    }
    Spy spy(&schema, window);
    lc.subscribe(channels, &Spy::onRaw, &spy);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    const int64_t start = nowUtime();
    const int64_t end = duration > 0 ? start + static_cast<int64_t>(duration * 1e6) : 0;
    const bool tty = isatty(STDOUT_FILENO) != 0 && !json;
    int64_t next_refresh = start + static_cast<int64_t>(refresh * 1e6);
    if (tty && !once) std::cout << "\033[?25l" << std::flush;  // hide the cursor
    while (!g_stop) {
        const int64_t now = nowUtime();
        if (end > 0 && now >= end) break;
        int64_t wake = once ? end : next_refresh;
        if (end > 0) wake = std::min(wake, end);
        const int timeout_ms = static_cast<int>(std::max<int64_t>(0, (wake - now) / 1000) + 1);
        if (lc.handleTimeout(std::min(timeout_ms, 100)) < 0) {
            if (g_stop || errno == EINTR) continue;  // Ctrl-C interrupts the wait
            if (tty && !once) std::cout << "\033[?25h" << std::flush;
            std::cerr << "stride-spy: LCM receive error\n";
            return 1;
        }
        if (!once && nowUtime() >= next_refresh) {
            const int64_t t = nowUtime();
            next_refresh = t + static_cast<int64_t>(refresh * 1e6);
            const auto rows = spy.monitor_.windowRows(t);
            if (json) {
                std::cout << "{\"utime\": " << t << ", \"window_s\": " << window
                          << ", \"channels\": " << rowsJson(rows);
                if (!channel.empty())
                    std::cout << ", \"message\": "
                              << lastMessage(spy.monitor_, channel, schema, true);
                std::cout << "}\n" << std::flush;
            } else {
                std::ostringstream o;
                if (tty) o << "\033[H\033[2J";
                o << "stride-spy  " << (url.empty() ? "(default LCM URL)" : url) << "  window "
                  << window << " s   Ctrl-C to quit\n\n"
                  << table(rows);
                if (!channel.empty())
                    o << "\n" << lastMessage(spy.monitor_, channel, schema, false);
                if (!tty) o << "\n";
                std::cout << o.str() << std::flush;
            }
        }
    }
    if (tty && !once) std::cout << "\033[?25h" << std::flush;
    if (once) {
        const int64_t t = nowUtime();
        const auto rows = spy.monitor_.totalRows(t);
        const double listened = static_cast<double>(t - start) * 1e-6;
        if (json) {
            std::cout << "{\"duration_s\": " << jsonNumber(listened)
                      << ", \"channels\": " << rowsJson(rows);
            if (!channel.empty())
                std::cout << ", \"message\": " << lastMessage(spy.monitor_, channel, schema, true);
            std::cout << "}\n";
        } else {
            std::cout << "stride-spy report over " << listened << " s\n" << table(rows);
            if (!channel.empty())
                std::cout << "\n" << lastMessage(spy.monitor_, channel, schema, false);
        }
    }
    return 0;
}
