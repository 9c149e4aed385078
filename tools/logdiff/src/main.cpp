// stride-logdiff A.lcmlog B.lcmlog [--channels CH,CH...] [--max-missing F]: compares two logs
// channel by channel, matching messages by utime (log_compare.hpp). Prints identical / differing
// / missing counts per channel. Exit 0 only if every compared channel has messages in both logs,
// every matched pair is byte-identical and at most F (fraction of the compared, default 0) are
// missing from one side; 1 otherwise; 2 for a usage error or an unreadable log.
// Default channels: every channel both logs hold, but PROC_STATUS, SIM_CLOCK, SIM_SYNC and
// GROUP_STATUS, which carry wall-clock figures (compute time, real-time factor) or who-answered-
// first order by design.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "stride/logdiff/log_compare.hpp"
#include "stride/logexport/lcmlog.hpp"

namespace {

std::map<std::string, std::vector<stride::logdiff::Payload>> readLog(const std::string& path) {
    std::map<std::string, std::vector<stride::logdiff::Payload>> out;
    stride::logexport::LogReader r(path);
    stride::logexport::LogEvent e;
    while (r.next(e)) out[e.channel].push_back(std::move(e.data));
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"stride-logdiff: are two logs' payloads byte-identical, channel by channel"};
    std::string a_path, b_path, channels;
    double max_missing = 0.0;
    app.add_option("a", a_path, "first log (.lcmlog)")->required();
    app.add_option("b", b_path, "second log (.lcmlog)")->required();
    app.add_option("--channels", channels,
                   "CH,CH,...: the channels to compare (default: see --help)");
    app.add_option("--max-missing", max_missing,
                   "fraction of the compared messages that may lack a partner (default 0)")
        ->check(CLI::Range(0.0, 1.0));
    CLI11_PARSE(app, argc, argv);
    std::map<std::string, std::vector<stride::logdiff::Payload>> a, b;
    try {
        a = readLog(a_path);
        b = readLog(b_path);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stride-logdiff: %s\n", e.what());
        return 2;
    }
    std::vector<std::string> list;
    if (!channels.empty()) {
        std::stringstream ss(channels);
        for (std::string c; std::getline(ss, c, ',');)
            if (!c.empty()) list.push_back(c);
    } else {
        const std::set<std::string> wall = {"PROC_STATUS", "SIM_CLOCK", "SIM_SYNC", "GROUP_STATUS"};
        for (const auto& [ch, v] : a)
            if (b.count(ch) > 0 && wall.count(ch) == 0) list.push_back(ch);
    }
    if (list.empty()) {
        std::fprintf(stderr, "stride-logdiff: no channel to compare\n");
        return 1;
    }
    bool ok = true;
    std::size_t total = 0, total_diff = 0;
    for (const auto& ch : list) {
        static const std::vector<stride::logdiff::Payload> none;
        const auto ia = a.find(ch);
        const auto ib = b.find(ch);
        const auto c = stride::logdiff::compareChannel(ch, ia == a.end() ? none : ia->second,
                                                       ib == b.end() ? none : ib->second);
        const bool missing_ok = static_cast<double>(c.only_a + c.only_b) <=
                                max_missing * static_cast<double>(c.compared);
        const bool good = c.identical() && missing_ok;
        std::printf("%-9s %s\n", good ? "identical" : "DIFFERENT",
                    stride::logdiff::describe(c).c_str());
        ok = ok && good;
        total += c.compared;
        total_diff += c.differing;
    }
    std::printf("%s: %zu channels, %zu messages compared, %zu differ\n",
                ok ? "IDENTICAL" : "DIFFERENT", list.size(), total, total_diff);
    return ok ? 0 : 1;
}
