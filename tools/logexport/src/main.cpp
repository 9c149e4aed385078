// stride-logexport: channels of an .lcmlog as CSV, channel list, per channel statistics.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "stride/lcmschema/codec.hpp"
#include "stride/lcmschema/schema.hpp"
#include "stride/logexport/lcmlog.hpp"

namespace {

using stride::lcmschema::jsonString;

void printList(const stride::logexport::LogStats& st, bool json) {
    if (json) {
        std::cout << "[";
        bool first = true;
        for (const auto& [name, c] : st.channels) {
            std::cout << (first ? "" : ",") << "\n  {\"channel\": " << jsonString(name)
                      << ", \"count\": " << c.count << ", \"type\": " << jsonString(c.type)
                      << ", \"mixed_types\": " << (c.mixed_types ? "true" : "false") << "}";
            first = false;
        }
        std::cout << "\n]\n";
        return;
    }
    std::printf("%-24s %10s  %s\n", "channel", "count", "type");
    for (const auto& [name, c] : st.channels)
        std::printf("%-24s %10lld  %s%s\n", name.c_str(), static_cast<long long>(c.count),
                    c.type.c_str(), c.mixed_types ? " (mixed types)" : "");
}

void printStats(const stride::logexport::LogStats& st, bool json) {
    if (json) {
        std::cout << "{\"events\": " << st.events
                  << ", \"truncated\": " << (st.truncated ? "true" : "false")
                  << ", \"skipped_bytes\": " << st.skipped_bytes << ", \"channels\": [";
        bool first = true;
        for (const auto& [name, c] : st.channels) {
            std::cout << (first ? "" : ",") << "\n  {\"channel\": " << jsonString(name)
                      << ", \"type\": " << jsonString(c.type) << ", \"count\": " << c.count
                      << ", \"bytes\": " << c.bytes << ", \"first_log_utime\": " << c.first_log_us
                      << ", \"last_log_utime\": " << c.last_log_us
                      << ", \"utime_count\": " << c.utime_count
                      << ", \"first_utime\": " << c.first_utime
                      << ", \"last_utime\": " << c.last_utime
                      << ", \"rate_utime_hz\": " << c.rateFromUtime()
                      << ", \"rate_log_hz\": " << c.rateFromLog() << "}";
            first = false;
        }
        std::cout << "\n]}\n";
        return;
    }
    std::printf("%-20s %-22s %8s %18s %18s %10s %10s\n", "channel", "type", "count", "first_utime",
                "last_utime", "rate_hz", "log_hz");
    for (const auto& [name, c] : st.channels) {
        std::printf("%-20s %-22s %8lld %18lld %18lld %10.2f %10.2f\n", name.c_str(), c.type.c_str(),
                    static_cast<long long>(c.count), static_cast<long long>(c.first_utime),
                    static_cast<long long>(c.last_utime), c.rateFromUtime(), c.rateFromLog());
    }
    std::printf("%lld events, %.3f s of log%s\n", static_cast<long long>(st.events),
                static_cast<double>(st.last_log_us - st.first_log_us) * 1e-6,
                st.truncated ? ", last event truncated" : "");
    if (st.skipped_bytes > 0)
        std::printf("%llu damaged bytes skipped\n",
                    static_cast<unsigned long long>(st.skipped_bytes));
}

int exportOne(const std::string& log, const std::string& channel, const std::string& out_path,
              const stride::lcmschema::Schema& schema) {
    stride::logexport::CsvResult r;
    if (out_path.empty() || out_path == "-") {
        r = stride::logexport::exportCsv(log, channel, schema, std::cout);
    } else {
        const std::string tmp = out_path + ".part";
        {
            std::ofstream f(tmp);
            if (!f) throw stride::logexport::LogError(out_path + ": cannot create CSV file");
            r = stride::logexport::exportCsv(log, channel, schema, f);
            if (!f.flush())
                throw stride::logexport::LogError(out_path + ": write failed (disk full?)");
        }
        std::filesystem::rename(tmp, out_path);
        std::cerr << "stride-logexport: " << channel << " (" << r.type << "): " << r.rows
                  << " rows x " << r.columns.size() + 1 << " columns -> " << out_path << "\n";
    }
    if (r.other_type > 0)
        std::cerr << "stride-logexport: warning: " << r.other_type << " messages on " << channel
                  << " of a type other than " << r.type << " skipped\n";
    if (r.undecodable > 0)
        std::cerr << "stride-logexport: warning: " << r.undecodable << " undecodable messages on "
                  << channel << " skipped\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Export channels of an LCM log (.lcmlog) as CSV, list channels, or print per channel "
        "statistics. Types are decoded from the .lcm schema."};
    std::string log, channel, out, all_dir, schema_dir;
    bool list = false, stats = false, json = false, types = false;
    app.add_option("log", log, "LCM log file");
    app.add_flag("--types", types,
                 "print the schema's types with their fingerprints (no log needed)");
    app.add_option("-c,--channel", channel, "channel to export as CSV");
    app.add_option("-o,--out", out, "CSV output file (default: stdout)");
    app.add_option("--all-channels", all_dir,
                   "export every decodable channel to DIR/<channel>.csv");
    app.add_flag("-l,--list", list, "list channels with message counts and types");
    app.add_flag("-s,--stats", stats,
                 "per channel: count, first/last utime, rate from utime and from log time");
    app.add_flag("--json", json, "machine-readable output for --list / --stats");
    app.add_option("--schema-dir", schema_dir,
                   "folder of the .lcm files (default: env STRIDE_LCM_SCHEMA_DIR, else the "
                   "project's lcmtypes/)");
    CLI11_PARSE(app, argc, argv);
    if (types) {
        try {
            const auto schema = stride::lcmschema::Schema::loadDefault(schema_dir);
            for (const auto& t : schema.types())
                std::printf("%s %016llx\n", t.fullName().c_str(),
                            static_cast<unsigned long long>(t.fingerprint));
            return 0;
        } catch (const std::exception& e) {
            std::cerr << "stride-logexport: " << e.what() << "\n";
            return 1;
        }
    }
    if (log.empty()) {
        std::cerr << "stride-logexport: missing the log file (see --help)\n";
        return 2;
    }
    const int modes =
        (list ? 1 : 0) + (stats ? 1 : 0) + (!channel.empty() ? 1 : 0) + (!all_dir.empty() ? 1 : 0);
    if (modes != 1) {
        std::cerr << "stride-logexport: give exactly one of --channel NAME, --list, --stats, "
                     "--all-channels DIR (see --help)\n";
        return 2;
    }
    try {
        const auto schema = stride::lcmschema::Schema::loadDefault(schema_dir);
        if (list || stats) {
            const auto st = stride::logexport::computeLogStats(log, &schema);
            if (list)
                printList(st, json);
            else
                printStats(st, json);
            return 0;
        }
        if (!channel.empty()) return exportOne(log, channel, out, schema);
        std::filesystem::create_directories(all_dir);
        const auto st = stride::logexport::computeLogStats(log, &schema);
        int failures = 0;
        for (const auto& [name, c] : st.channels) {
            if (c.type.empty() || c.type[0] == '?') {
                std::cerr << "stride-logexport: " << name << ": unknown type " << c.type
                          << ", skipped\n";
                continue;
            }
            try {
                exportOne(log, name, (std::filesystem::path(all_dir) / (name + ".csv")).string(),
                          schema);
            } catch (const std::exception& e) {
                std::cerr << "stride-logexport: " << e.what() << "\n";
                ++failures;
            }
        }
        return failures == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "stride-logexport: " << e.what() << "\n";
        return 1;
    }
}
