// stride-bench-report: system figures of a group run from its log — real-time factor (simulated /
// wall time), per-process compute time as a fraction of the period, period jitter (from
// PROC_STATUS) and the sensor-to-servo-command latency (SERVO_CMD utime - source_utime, and the
// partial latencies of EST_STATE and JOINT_CMD).
#include <CLI/CLI.hpp>
#include <stride/est_state_t.hpp>
#include <stride/joint_cmd_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/servo_cmd_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_sync_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "stride/lcmtypes/checked.hpp"
#include "stride/logexport/lcmlog.hpp"
#include "stride/node/resource_usage.hpp"

namespace {

// Nearest-rank quantile; NaN for no data.
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}
double maxOf(const std::vector<double>& v) {
    return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

struct Proc {
    std::string clock;
    double rate_target_hz = 0.0;
    std::vector<double> rate, jit50, jit99, jitmax, cmean, cp99, cmax, frac;
    int64_t ticks = 0, overruns = 0, rejected = 0;
    std::string state;
};

struct Latency {
    std::vector<double> us;        // every message
    std::vector<double> first_us;  // the first message carrying a newer source sample
    int64_t last_source = -1;
    int64_t missing = 0;  // source_utime unset (<= 0)
};

template <class T>
bool decode(const stride::logexport::LogEvent& ev, T& m) {
    return stride::lcmtypes::safeDecode(ev.data.data(), ev.data.size(), m).ok();
}

void addLatency(Latency& l, int64_t utime, int64_t source_utime) {
    if (source_utime <= 0) {
        ++l.missing;
        return;
    }
    l.us.push_back(static_cast<double>(utime - source_utime));
    // First appearance (issue 17): how long a new IMU sample takes to reach this channel at
    // all, without the repeats of the same sample that a faster loop downstream sends.
    if (source_utime > l.last_source) {
        l.first_us.push_back(static_cast<double>(utime - source_utime));
        l.last_source = source_utime;
    }
}

void printLatency(const char* what, const Latency& l, bool first) {
    const auto& us = first ? l.first_us : l.us;
    if (us.empty()) {
        std::printf("  %-34s no samples with source_utime (%lld without)\n", what,
                    static_cast<long long>(l.missing));
        return;
    }
    std::printf("  %-34s %9.0f %9.0f %9.0f %9.0f %8zu\n", what, quantile(us, 0.5),
                quantile(us, 0.99), maxOf(us), *std::min_element(us.begin(), us.end()), us.size());
}

// Each process's exit line (node/resource_usage.hpp) from the launcher's per-process logs in
// `dir`; a respawned process's lives add up.
std::map<std::string, stride::node::ResourceUsage> readResourceUsage(const std::string& dir) {
    std::map<std::string, stride::node::ResourceUsage> by_name;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".log") continue;
        std::ifstream in(entry.path());
        std::string line;
        while (std::getline(in, line)) {
            const auto r = stride::node::parseResourceUsage(line);
            if (!r) continue;
            auto& u = by_name[r->name];
            u.cpu_user_us += r->usage.cpu_user_us;
            u.cpu_sys_us += r->usage.cpu_sys_us;
            u.voluntary_switches += r->usage.voluntary_switches;
            u.involuntary_switches += r->usage.involuntary_switches;
        }
    }
    return by_name;
}

void printResourceUsage(const std::map<std::string, stride::node::ResourceUsage>& by_name,
                        double sim_ms) {
    std::printf(
        "\nCost per simulated ms, load-independent (getrusage over each process's life, all its "
        "threads, start-up included)\n");
    if (by_name.empty()) {
        std::printf("  no 'resources at exit' line in the process logs\n");
        return;
    }
    std::printf("  %-16s %12s %12s %12s %12s\n", "process", "cpu us/ms", "sys share", "vol sw/ms",
                "invol sw/ms");
    stride::node::ResourceUsage total;
    const auto row = [&](const std::string& name, const stride::node::ResourceUsage& u) {
        std::printf("  %-16s %12.1f %12.2f %12.2f %12.2f\n", name.c_str(), u.cpuUs() / sim_ms,
                    u.cpuUs() > 0 ? static_cast<double>(u.cpu_sys_us) / u.cpuUs() : 0.0,
                    u.voluntary_switches / sim_ms, u.involuntary_switches / sim_ms);
    };
    for (const auto& [name, u] : by_name) {
        row(name, u);
        total.cpu_user_us += u.cpu_user_us;
        total.cpu_sys_us += u.cpu_sys_us;
        total.voluntary_switches += u.voluntary_switches;
        total.involuntary_switches += u.involuntary_switches;
    }
    row("sum", total);
    // On n cores the group cannot run faster than n / (its CPU time per simulated time).
    std::printf(
        "  cpu-time bound                      %.3f x real time on 1 core (sum of CPU "
        "time: %.1f us per simulated ms)\n",
        1e3 / (total.cpuUs() / sim_ms), total.cpuUs() / sim_ms);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"System figures of a group run from its log"};
    std::string log, title;
    double wall_s = 0.0, skip_s = 1.0;
    app.add_option("log", log, "the run's log.lcmlog")->required();
    app.add_option("--wall-s", wall_s,
                   "wall time measured around the run (start-up included) [s]: adds the "
                   "real-time factor simulated time / this");
    app.add_option("--skip-s", skip_s,
                   "leave out PROC_STATUS windows and latency samples of the first S seconds of "
                   "the log (start-up)")
        ->capture_default_str();
    app.add_option("--title", title, "heading");
    std::string process_logs;
    app.add_option("--process-logs", process_logs,
                   "the run's logs/ folder: adds each process's CPU time and context switches "
                   "per simulated ms (its 'resources at exit' line)");
    CLI11_PARSE(app, argc, argv);

    std::map<std::string, Proc> procs;
    Latency lat_servo, lat_joint, lat_est;
    // The servo driver's share: first SERVO_CMD minus first JOINT_CMD of the same IMU sample.
    Latency forward;
    std::map<int64_t, int64_t> joint_first_utime;
    std::map<std::string, int64_t> per_channel;  // messages in the log (each one datagram)
    std::vector<double> rtf_msg;
    int64_t clk_first_utime = -1, clk_last_utime = -1, clk_first_log = 0, clk_last_log = 0;
    int64_t log_first = -1, log_last = 0, clk_count = 0, paused = 0;
    bool lockstep = false;
    int64_t bad = 0;
    // The barrier's round trips: SIM_CLOCK steps that some participant answered (SIM_SYNC with
    // utime >= 0; -1 is a hello).
    std::set<int64_t> answered_clocks;
    int64_t answers = 0;
    try {
        stride::logexport::LogReader reader(log);
        stride::logexport::LogEvent ev;
        while (reader.next(ev)) {
            if (log_first < 0) log_first = ev.timestamp_us;
            log_last = ev.timestamp_us;
            ++per_channel[ev.channel];
            const bool warm = static_cast<double>(ev.timestamp_us - log_first) >= skip_s * 1e6;
            if (ev.channel == "SIM_CLOCK") {
                stride::sim_clock_t m{};
                if (!decode(ev, m)) {
                    ++bad;
                    continue;
                }
                if (clk_first_utime < 0) {
                    clk_first_utime = m.utime;
                    clk_first_log = ev.timestamp_us;
                }
                clk_last_utime = m.utime;
                clk_last_log = ev.timestamp_us;
                ++clk_count;
                lockstep = m.lockstep;
                if (m.paused) ++paused;
                if (warm && m.real_time_factor > 0.0) rtf_msg.push_back(m.real_time_factor);
            } else if (ev.channel == "SIM_SYNC") {
                stride::sim_sync_t m{};
                if (!decode(ev, m)) {
                    ++bad;
                    continue;
                }
                if (m.utime >= 0) {
                    ++answers;
                    answered_clocks.insert(m.utime);
                }
            } else if (ev.channel == "PROC_STATUS") {
                stride::proc_status_t m{};
                if (!decode(ev, m)) {
                    ++bad;
                    continue;
                }
                auto& p = procs[m.process];
                p.clock = m.clock;
                p.rate_target_hz = m.rate_target_hz;
                p.ticks = m.ticks;
                p.overruns = m.overruns;
                p.rejected = m.rejected_total;
                p.state = m.state;
                if (!warm) continue;
                p.rate.push_back(m.rate_achieved_hz);
                p.jit50.push_back(m.jitter_p50_us);
                p.jit99.push_back(m.jitter_p99_us);
                p.jitmax.push_back(m.jitter_max_us);
                p.cmean.push_back(m.compute_mean_us);
                p.cp99.push_back(m.compute_p99_us);
                p.cmax.push_back(m.compute_max_us);
                p.frac.push_back(m.compute_fraction);
            } else if (ev.channel == "SERVO_CMD" && warm) {
                stride::servo_cmd_t m{};
                if (!decode(ev, m))
                    ++bad;
                else {
                    const bool first = m.source_utime > lat_servo.last_source;
                    addLatency(lat_servo, m.utime, m.source_utime);
                    const auto j = joint_first_utime.find(m.source_utime);
                    if (first && j != joint_first_utime.end())
                        forward.first_us.push_back(static_cast<double>(m.utime - j->second));
                }
            } else if (ev.channel == "JOINT_CMD" && warm) {
                stride::joint_cmd_t m{};
                if (!decode(ev, m))
                    ++bad;
                else {
                    if (m.source_utime > lat_joint.last_source)
                        joint_first_utime[m.source_utime] = m.utime;
                    addLatency(lat_joint, m.utime, m.source_utime);
                }
            } else if (ev.channel == "EST_STATE" && warm) {
                stride::est_state_t m{};
                if (!decode(ev, m))
                    ++bad;
                else
                    addLatency(lat_est, m.utime, m.source_utime);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stride-bench-report: %s\n", e.what());
        return 1;
    }
    if (log_first < 0) {
        std::fprintf(stderr, "stride-bench-report: %s has no events\n", log.c_str());
        return 1;
    }

    if (!title.empty()) std::printf("=== %s ===\n", title.c_str());
    std::printf("log %s: %.2f s of log\n", log.c_str(), (log_last - log_first) / 1e6);
    if (bad > 0)
        std::printf("  (%lld undecodable messages skipped)\n", static_cast<long long>(bad));

    std::printf("\nReal-time factor (simulated s / wall s)\n");
    if (clk_count == 0) {
        std::printf("  no SIM_CLOCK in the log\n");
    } else {
        const double sim_s = (clk_last_utime - clk_first_utime) / 1e6;
        const double clk_wall_s = (clk_last_log - clk_first_log) / 1e6;
        std::printf("  clock mode                          %s\n", lockstep ? "lockstep" : "wall");
        std::printf("  simulated time                      %.3f s (%lld SIM_CLOCK steps%s)\n",
                    sim_s, static_cast<long long>(clk_count), paused > 0 ? ", some paused" : "");
        if (clk_wall_s > 0)
            std::printf("  RTF, SIM_CLOCK span in the log      %.3f (%.3f s wall)\n",
                        sim_s / clk_wall_s, clk_wall_s);
        if (wall_s > 0)
            std::printf(
                "  RTF, around the whole run           %.3f (%.3f s wall incl. start/stop)\n",
                sim_s / wall_s, wall_s);
        if (!rtf_msg.empty())
            std::printf("  SIM_CLOCK real_time_factor          p50 %.3f  min %.3f  max %.3f\n",
                        quantile(rtf_msg, 0.5), *std::min_element(rtf_msg.begin(), rtf_msg.end()),
                        maxOf(rtf_msg));
        // What lockstep moves (issue 17, item 2): datagrams per simulated ms, each delivered to
        // every socket of the group; SIM_SYNC are the barrier's answers.
        if (sim_s > 0) {
            int64_t total = 0;
            std::string top;
            std::vector<std::pair<int64_t, std::string>> by_count;
            for (const auto& [ch, n] : per_channel) {
                total += n;
                by_count.emplace_back(n, ch);
            }
            std::sort(by_count.rbegin(), by_count.rend());
            for (std::size_t i = 0; i < by_count.size() && i < 8; ++i) {
                char item[96];
                std::snprintf(item, sizeof item, "%s%s %.2f", i ? ", " : "",
                              by_count[i].second.c_str(), by_count[i].first / (sim_s * 1e3));
                top += item;
            }
            std::printf("  datagrams per simulated ms          %.2f (%s)\n", total / (sim_s * 1e3),
                        top.c_str());
            if (lockstep)
                std::printf(
                    "  barrier round trips per sim. ms     %.3f (%.2f answers per round trip)\n",
                    static_cast<double>(answered_clocks.size()) / (sim_s * 1e3),
                    answered_clocks.empty() ? 0.0
                                            : static_cast<double>(answers) /
                                                  static_cast<double>(answered_clocks.size()));
            if (!process_logs.empty()) {
                try {
                    printResourceUsage(readResourceUsage(process_logs), sim_s * 1e3);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "stride-bench-report: %s: %s\n", process_logs.c_str(),
                                 e.what());
                    return 1;
                }
            }
        }
    }

    std::printf(
        "\nPer process (PROC_STATUS windows after the first %.1f s; medians over the "
        "1 s windows, max = worst window)\n",
        skip_s);
    std::printf("  %-16s %5s %7s %8s %9s %9s %9s %8s %8s %9s %9s %8s %8s\n", "process", "clock",
                "rate_hz", "achieved", "cmp_mean", "cmp_p99", "cmp_max", "frac", "frac_max",
                "jit_p50", "jit_p99", "jit_max", "overrun");
    std::printf("  %-16s %5s %7s %8s %9s %9s %9s %8s %8s %9s %9s %8s %8s\n", "", "", "", "", "us",
                "us", "us", "p99/T", "p99/T", "us", "us", "us", "");
    if (procs.empty()) std::printf("  no PROC_STATUS in the log\n");
    for (const auto& [name, p] : procs) {
        std::printf(
            "  %-16s %5s %7.0f %8.1f %9.1f %9.1f %9.1f %8.4f %8.4f %9.1f %9.1f %8.0f %8lld\n",
            name.c_str(), p.clock.c_str(), p.rate_target_hz, quantile(p.rate, 0.5),
            quantile(p.cmean, 0.5), quantile(p.cp99, 0.5), maxOf(p.cmax), quantile(p.frac, 0.5),
            maxOf(p.frac), quantile(p.jit50, 0.5), quantile(p.jit99, 0.5), maxOf(p.jitmax),
            static_cast<long long>(p.overruns));
    }
    std::printf(
        "  (frac = compute p99 / period; jitter = |start - deadline|; in lockstep the "
        "jitter is on the simulated clock)\n");
    // Compute-only bound: what lockstep would reach if moving messages and waiting cost nothing,
    // 1 / (the processes' compute per simulated second) = 1 / sum(compute_mean * rate).
    double compute_s_per_s = 0.0;
    for (const auto& [name, p] : procs) {
        const double mean_us = quantile(p.cmean, 0.5);
        if (std::isfinite(mean_us)) compute_s_per_s += mean_us * 1e-6 * p.rate_target_hz;
    }
    if (lockstep && compute_s_per_s > 0.0)
        std::printf(
            "  compute-only bound                  %.3f x real time (sum of compute_mean x rate = "
            "%.1f ms per simulated s)\n",
            1.0 / compute_s_per_s, 1e3 * compute_s_per_s);

    std::printf(
        "\nLatency, utime - source_utime (source = the IMU sample the chain started "
        "from)%s\n",
        lockstep ? " — lockstep: simulated microseconds" : "");
    std::printf("  %-34s %9s %9s %9s %9s %8s\n", "", "p50 us", "p99 us", "max us", "min us",
                "samples");
    printLatency("IMU -> EST_STATE", lat_est, false);
    printLatency("IMU -> JOINT_CMD", lat_joint, false);
    printLatency("IMU -> SERVO_CMD (sensor-to-servo)", lat_servo, false);
    std::printf("  first appearance (the first message carrying a new IMU sample):\n");
    printLatency("IMU -> EST_STATE, first", lat_est, true);
    printLatency("IMU -> JOINT_CMD, first", lat_joint, true);
    printLatency("IMU -> SERVO_CMD, first", lat_servo, true);
    printLatency("JOINT_CMD -> SERVO_CMD, first", forward, true);
    return 0;
}
