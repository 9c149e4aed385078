// stride-nav: one NAV_GOAL to the step planner (steering paper §7): walk along a direction, pass
// a door line, walk to a destination, or stop steering. World frame of the step planner's
// odometry: origin at the CoM where the planner started, x along the estimator's zero yaw.
// Scripted runs use the scenario's `nav` events instead (deterministic in lockstep).
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <stride/nav_goal_t.hpp>

#include "stride/node/group_clock.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    CLI::App app{
        "stride-nav: one NAV_GOAL steering target (run it where the group's LCM traffic is: "
        "`tools/stride nav` enters the run's network namespace). The step planner steers with it "
        "when step_planner.steering.enabled (config/overlays/steering.yaml)"};
    std::string mode, url, channel = "NAV_GOAL";
    double heading_deg = 0.0, door_y = 0.0, door_gain = 0.8, x = 0.0, y = 0.0, speed = 0.1;
    bool dry_run = false;
    app.add_option("mode", mode, "direction | door | destination | none")
        ->required()
        ->check(CLI::IsMember({"direction", "door", "destination", "none"}));
    app.add_option("--heading-deg", heading_deg, "direction: walking direction, deg CCW from x")
        ->check(CLI::Range(-360.0, 360.0));
    app.add_option("--door-y", door_y, "door: the line y = Y [m]")
        ->check(CLI::Range(-100.0, 100.0));
    app.add_option("--k1", door_gain, "door: gain k1 of eq. (53) [rad/m], 0 < k1 < 1")
        ->capture_default_str()
        ->check(CLI::Range(1e-6, 1.0 - 1e-6));
    app.add_option("--x", x, "destination: x [m]")->check(CLI::Range(-1000.0, 1000.0));
    app.add_option("--y", y, "destination: y [m]")->check(CLI::Range(-1000.0, 1000.0));
    app.add_option("--speed", speed, "speed_m_s field (the speed stays WALK_CMD's)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 2.0));
    app.add_option("--lcm-url", url, "LCM URL (default: env LCM_DEFAULT_URL)");
    app.add_option("--channel", channel, "channel")->capture_default_str();
    app.add_flag("--dry-run", dry_run, "print the goal, publish nothing");
    CLI11_PARSE(app, argc, argv);

    stride::nav_goal_t m{};
    m.mode = mode == "direction"     ? stride::nav_goal_t::MODE_DIRECTION
             : mode == "door"        ? stride::nav_goal_t::MODE_DOOR
             : mode == "destination" ? stride::nav_goal_t::MODE_DESTINATION
                                     : stride::nav_goal_t::MODE_NONE;
    m.heading_rad = heading_deg * M_PI / 180.0;
    m.door_y_m = door_y;
    m.door_gain = door_gain;
    m.target_x_m = x;
    m.target_y_m = y;
    m.speed_m_s = speed;
    char what[200];
    std::snprintf(what, sizeof what,
                  "%s (heading %g deg, door y %g m k1 %g, destination (%g, %g) m)", mode.c_str(),
                  heading_deg, door_y, door_gain, x, y);
    if (dry_run) {
        std::printf("stride-nav: would publish %s on %s\n", what, channel.c_str());
        return 0;
    }
    return stride::node::publishOnce("stride-nav", url, channel, m, what);
}
