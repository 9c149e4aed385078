// stride-fast: runs a lockstep process group (config/groups/*.yaml) in ONE OS process, far faster
// than the multi-process lockstep and with byte-identical payloads (hosted_group.hpp).
//   stride-fast GROUP.yaml [--out RUNDIR] [--set KEY=VALUE]... [--duration S]
// Writes the run folder a `stride-launch run` writes: log.lcmlog (LCM's event-log format),
// group.yaml (the resolved group), config/ (each process's resolved configuration), launcher.log
// (status lines), logs/. Exit code: 0 when the run ended as its group says (the scenario's end),
// 1 when a process failed, 2 for a group file or configuration that cannot run.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "hosted_group.hpp"
#include "stride/common/config.hpp"
#include "stride/node/resource_usage.hpp"

#ifndef STRIDE_FAST_SOURCE_DIR
#define STRIDE_FAST_SOURCE_DIR ""
#endif

namespace fs = std::filesystem;

namespace {

std::string selfDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : exe.parent_path().string();
}

std::string timeText(const char* format) {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, format, &tm);
    return buf;
}

fs::path runsRoot() {
    if (const char* r = std::getenv("STRIDE_RUNS_DIR"); r != nullptr && *r != '\0') return r;
    return fs::current_path() / "runs";
}

fs::path newRunDir() {
    const fs::path base = runsRoot() / timeText("%Y%m%d-%H%M%S");
    fs::path p = base;
    for (int i = 2; fs::exists(p); ++i) p = base.string() + "-" + std::to_string(i);
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"stride-fast: a lockstep process group hosted in one OS process (memq://)"};
    std::string file, out;
    std::vector<std::string> sets;
    double duration_s = 0.0;
    app.add_option("group", file, "group file (config/groups/*.yaml)")->required();
    app.add_option("--out", out, "run folder (default runs/<YYYYmmdd-HHMMSS>)");
    app.add_option("--set", sets, "KEY=VALUE: a variable or a value of the group file");
    app.add_option("--duration", duration_s, "end the run after S wall seconds");
    CLI11_PARSE(app, argc, argv);

    const fs::path run_dir = out.empty() ? newRunDir() : fs::absolute(out);
    stride::launcher::GroupConfig group;
    try {
        group = stride::launcher::loadGroupConfig(
            file,
            stride::launcher::builtinVars(file, run_dir.string(), selfDir(),
                                          STRIDE_FAST_SOURCE_DIR),
            sets);
    } catch (const stride::launcher::GroupConfigError& e) {
        std::cerr << "stride-fast: bad group file: " << e.what() << "\n";
        return 2;
    }
    fs::create_directories(run_dir / "logs");
    std::ofstream(run_dir / "group.yaml") << stride::launcher::dumpGroupConfig(group);
    if (out.empty()) {
        const fs::path latest = runsRoot() / "latest";
        std::error_code ec;
        fs::remove(latest, ec);
        fs::create_directory_symlink(run_dir.filename(), latest, ec);
    }
    std::ofstream status(run_dir / "launcher.log", std::ios::app);
    const auto log = [&](const std::string& msg) {
        const std::string line =
            "stride-fast[" + group.group + "] " + timeText("%H:%M:%S") + " " + msg;
        std::cerr << line << std::endl;
        status << line << std::endl;
    };
    log("group '" + group.group + "' from " + file + ", run folder " + run_dir.string() +
        ", hosted in one process (pid " + std::to_string(getpid()) + ", memq://)");
    stride::fast::FastRunOptions opt;
    opt.run_dir = run_dir.string();
    opt.max_wall_s = duration_s;
    opt.log = log;
    int code = 1;
    try {
        const auto r = stride::fast::runHostedGroup(group, opt);
        char figures[200];
        std::snprintf(figures, sizeof figures,
                      "%lld steps, %.3f s simulated in %.3f s wall (%.2fx real time), %lld "
                      "messages logged",
                      static_cast<long long>(r.steps), r.sim_s, r.wall_s,
                      r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, static_cast<long long>(r.messages));
        log(r.reason + ": " + figures);
        code = r.exit_code;
    } catch (const stride::common::ConfigError& e) {
        log(std::string("configuration error: ") + e.what());
        code = 2;
    } catch (const std::exception& e) {
        log(std::string("cannot run the group: ") + e.what());
        code = 2;
    }
    // The whole group's cost in this one OS process, in the line a multi-process group's processes
    // print at exit (stride-bench-report --process-logs RUNDIR/logs).
    std::ofstream(run_dir / "logs" / "stride-fast.log")
        << stride::node::formatResourceUsage("stride-fast",
                                             stride::node::resourceUsageOfThisProcess())
        << "\n";
    log("group stopped" + (code != 0 ? ", exit code " + std::to_string(code) : std::string()));
    return code;
}
