// stride-push: one SIM_CONTROL command to the simulator — a push (force on a link for a
// duration), a terrain change, reset, pause or resume. For interactive experiments; scripted
// runs use the scenario's events instead (deterministic in lockstep).
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <stride/sim_control_t.hpp>

#include "stride/node/group_clock.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace {

// "1,2,3" -> exactly n finite numbers; throws with the option's name otherwise.
std::vector<double> parseList(const std::string& opt, const std::string& s, std::size_t min_n,
                              std::size_t max_n) {
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
        std::size_t used = 0;
        double x = 0.0;
        try {
            x = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        while (used < item.size() && item[used] == ' ') ++used;
        if (used == 0 || used != item.size() || !std::isfinite(x))
            throw CLI::ValidationError(opt,
                                       "'" + item + "' is not a finite number (in '" + s + "')");
        v.push_back(x);
    }
    if (v.size() < min_n || v.size() > max_n)
        throw CLI::ValidationError(opt, "expected " + std::to_string(min_n) +
                                            (max_n > min_n ? "-" + std::to_string(max_n) : "") +
                                            " comma-separated numbers, got '" + s + "'");
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "stride-push: one SIM_CONTROL command to the simulator (run it where the group's LCM "
        "traffic is: `tools/stride push` enters the run's network namespace)"};
    std::string force, point = "0,0,0", link = "trunk", terrain, url, channel = "SIM_CONTROL";
    double duration_s = 0.1;
    bool reset = false, pause = false, resume = false, dry_run = false;
    app.add_option("--force-n", force, "FX,FY,FZ: push force, world frame [N]");
    app.add_option("--point", point, "X,Y,Z: point of application in the link frame [m]")
        ->capture_default_str();
    app.add_option("--duration", duration_s, "push duration [s] (0 < S <= 60)")
        ->capture_default_str();
    app.add_option("--link", link, "link that is pushed")->capture_default_str();
    app.add_option("--terrain", terrain,
                   "HEIGHT,X[,SLOPE]: floor step of HEIGHT m from x = X m, slope rad "
                   "(0,0,0 flat)");
    app.add_flag("--reset", reset, "reset the robot to its start pose");
    app.add_flag("--pause", pause, "pause the simulation");
    app.add_flag("--resume", resume, "resume the simulation");
    app.add_option("--lcm-url", url, "LCM URL (default: env LCM_DEFAULT_URL)");
    app.add_option("--channel", channel, "channel")->capture_default_str();
    app.add_flag("--dry-run", dry_run, "print the command, publish nothing");
    CLI11_PARSE(app, argc, argv);

    stride::sim_control_t m{};
    m.gyro_scale[0] = m.gyro_scale[1] = m.gyro_scale[2] = 1.0;
    int commands = 0;
    std::string what;
    try {
        if (!force.empty()) {
            ++commands;
            const auto f = parseList("--force-n", force, 3, 3);
            const auto p = parseList("--point", point, 3, 3);
            if (!(duration_s > 0.0 && duration_s <= 60.0))
                throw CLI::ValidationError(
                    "--duration", "must be in (0, 60] s, got " + std::to_string(duration_s));
            if (link.empty()) throw CLI::ValidationError("--link", "must not be empty");
            m.command = stride::sim_control_t::PUSH;
            m.link = link;
            for (int k = 0; k < 3; ++k) {
                m.force_n[k] = f[k];
                m.point_m[k] = p[k];
            }
            m.duration_s = duration_s;
            char b[256];
            std::snprintf(b, sizeof b, "PUSH %s force (%g, %g, %g) N at (%g, %g, %g) m for %g s",
                          link.c_str(), f[0], f[1], f[2], p[0], p[1], p[2], duration_s);
            what = b;
        }
        if (!terrain.empty()) {
            ++commands;
            const auto t = parseList("--terrain", terrain, 2, 3);
            m.command = stride::sim_control_t::TERRAIN;
            m.step_height_m = t[0];
            m.step_x_m = t[1];
            m.slope_rad = t.size() > 2 ? t[2] : 0.0;
            char b[200];
            std::snprintf(b, sizeof b, "TERRAIN step %g m at x = %g m, slope %g rad",
                          m.step_height_m, m.step_x_m, m.slope_rad);
            what = b;
        }
        if (reset) ++commands, m.command = stride::sim_control_t::RESET, what = "RESET";
        if (pause) ++commands, m.command = stride::sim_control_t::PAUSE, what = "PAUSE";
        if (resume) ++commands, m.command = stride::sim_control_t::RESUME, what = "RESUME";
        if (commands != 1)
            throw CLI::ValidationError(
                "command", commands == 0
                               ? "give one of --force-n, --terrain, --reset, --pause, --resume"
                               : "give only one of --force-n, --terrain, --reset, --pause, "
                                 "--resume");
    } catch (const CLI::Error& e) {
        return app.exit(e);
    }
    if (dry_run) {
        std::printf("stride-push: would publish %s on %s\n", what.c_str(), channel.c_str());
        return 0;
    }
    return stride::node::publishOnce("stride-push", url, channel, m, what);
}
