// scenario (stride_proc_scenario): plays a timed script of operator and world events (walking
// commands, pushes, terrain, IMU errors, calibration commands) on the group's clock, then exits,
// which ends the run. In lockstep it is a participant like any process, so events land on the same
// simulated instant in every run.
//
// Scenario file: name, duration_s, events (a list of {t: s, <kind>: {...}}; kinds: walk, stop,
// push, terrain, ground {model: rigid|soft}, estop {stop: bool}, imu_errors, trunk_hold,
// trunk_move, calibrate, nav),
// and optionally
// end_after_fall_s: end the run that long after SIM_TRUTH first says the robot fell (an on/off
// test needs the fall, not the minutes of a robot lying on the floor), and walk_cmd: false, for an
// operator at the wheel (tools/stride teleop): the player sends no WALK_CMD of its own, which would
// override the operator's. duration_s: 0 means no end (the run ends with `tools/stride stop`).

#include <stride/calib_cmd_t.hpp>
#include <stride/estop_t.hpp>
#include <stride/nav_goal_t.hpp>
#include <stride/sim_control_t.hpp>
#include <stride/sim_truth_t.hpp>
#include <stride/walk_cmd_t.hpp>

#include <algorithm>
#include <cstdio>

#include "scenario.hpp"
#include "stride/node/options.hpp"

namespace stride::processes {
namespace {

struct Event {
    int64_t t_us = 0;
    std::string kind;
    walk_cmd_t walk{};
    sim_control_t sim{};
    calib_cmd_t calib{};
    nav_goal_t nav{};
    estop_t estop{};
};

void copy3(const std::vector<double>& v, double* out) {
    std::copy(v.begin(), v.end(), out);
}

Event parseEvent(const common::Config& c) {
    Event e;
    e.t_us = static_cast<int64_t>(std::llround(c.getInRange("t", 0.0, 1e6) * 1e6));
    int kinds = 0;
    if (c.has("walk")) {
        ++kinds;
        auto w = c.section("walk");
        e.kind = "walk";
        e.walk.walk = true;
        e.walk.vx_m_s = w.getInRange("vx_m_s", 0.0, -2.0, 2.0);
        e.walk.vy_m_s = w.getInRange("vy_m_s", 0.0, -2.0, 2.0);
        e.walk.wz_rad_s = w.getInRange("wz_rad_s", 0.0, -5.0, 5.0);
    }
    if (c.has("stop")) {
        ++kinds;
        c.optionalSection("stop");
        e.kind = "walk";
        e.walk.walk = false;
    }
    if (c.has("push")) {
        ++kinds;
        auto p = c.section("push");
        e.kind = "sim";
        e.sim.command = sim_control_t::PUSH;
        e.sim.link = p.get<std::string>("link", "trunk");
        copy3(p.getVector("force_n", 3, {}), e.sim.force_n);
        copy3(p.getVector("point_m", 3, {0, 0, 0}), e.sim.point_m);
        e.sim.duration_s = p.getInRange("duration_s", 0.1, 0.0, 60.0);
    }
    if (c.has("terrain")) {
        ++kinds;
        auto p = c.section("terrain");
        e.kind = "sim";
        e.sim.command = sim_control_t::TERRAIN;
        e.sim.step_height_m = p.getInRange("step_height_m", 0.0, -0.2, 0.2);
        e.sim.step_x_m = p.getInRange("step_x_m", 0.0, -100.0, 100.0);
        e.sim.slope_rad = p.getInRange("slope_rad", 0.0, -0.5, 0.5);
    }
    if (c.has("ground")) {
        // The simulator's ground contact model from here on (steering paper §6.2 rigid, §6.3
        // soft; the soft ground's stiffness and damping are sim.contact.soft).
        ++kinds;
        auto p = c.section("ground");
        e.kind = "sim";
        e.sim.command = sim_control_t::GROUND;
        const auto m = p.get<std::string>("model");
        if (m != "rigid" && m != "soft") p.fail("model", "must be 'rigid' or 'soft'");
        e.sim.ground_model = m == "soft" ? sim_control_t::GROUND_SOFT : sim_control_t::GROUND_RIGID;
    }
    if (c.has("estop")) {
        // ESTOP: servo_driver's safe state (position servos hold, torque drives damp) until a
        // release ({stop: false}).
        ++kinds;
        auto p = c.section("estop");
        e.kind = "estop";
        e.estop.stop = p.get<bool>("stop", true);
    }
    if (c.has("imu_errors")) {
        ++kinds;
        auto p = c.section("imu_errors");
        e.kind = "sim";
        e.sim.command = sim_control_t::IMU_ERRORS;
        copy3(p.getVector("gyro_bias_rad_s", 3, {0, 0, 0}), e.sim.gyro_bias_rad_s);
        copy3(p.getVector("gyro_scale", 3, {1, 1, 1}), e.sim.gyro_scale);
        e.sim.temperature_c = p.getInRange("temperature_c", 35.0, -40.0, 120.0);
    }
    if (c.has("trunk_hold")) {
        ++kinds;
        auto p = c.section("trunk_hold");
        e.kind = "sim";
        e.sim.command = sim_control_t::TRUNK_HOLD;
        e.sim.enable = p.get<bool>("enable", true);
        copy3(p.getVector("pos_m", 3, {0, 0, 0.5}), e.sim.hold_pos_m);
        copy3(p.getVector("rpy_rad", 3, {0, 0, 0}), e.sim.hold_rpy_rad);
    }
    if (c.has("trunk_move")) {
        // Moves the held trunk to a pose at constant rate over duration_s (the IMU sees the
        // motion); an arrival TRUNK_HOLD is added at t + duration_s (see main).
        ++kinds;
        auto p = c.section("trunk_move");
        e.kind = "sim";
        e.sim.command = sim_control_t::TRUNK_HOLD;
        e.sim.enable = true;
        copy3(p.getVector("pos_m", 3, {0, 0, 0.6}), e.sim.hold_pos_m);
        copy3(p.getVector("rpy_rad", 3, {0, 0, 0}), e.sim.hold_rpy_rad);
        e.sim.duration_s = p.getInRange("duration_s", 1.0, 0.01, 600.0);
    }
    if (c.has("calibrate")) {
        ++kinds;
        auto p = c.section("calibrate");
        e.kind = "calib";
        const auto k = p.get<std::string>("kind");
        if (k == "gyro_scale_low")
            e.calib.kind = calib_cmd_t::GYRO_SCALE_LOW;
        else if (k == "gyro_scale_high")
            e.calib.kind = calib_cmd_t::GYRO_SCALE_HIGH;
        else if (k == "orientation_offset")
            e.calib.kind = calib_cmd_t::ORIENTATION_OFFSET;
        else if (k == "gyro_bias")
            e.calib.kind = calib_cmd_t::GYRO_BIAS;
        else
            p.fail("kind",
                   "unknown calibration '" + k +
                       "' (gyro_scale_low, gyro_scale_high, orientation_offset, gyro_bias)");
        e.calib.duration_s = p.getInRange("duration_s", 5.0, 0.1, 600.0);
        e.calib.reference_angle_rad = p.getInRange("reference_angle_rad", 0.0, -100.0, 100.0);
    }
    if (c.has("nav")) {
        ++kinds;
        auto p = c.section("nav");
        e.kind = "nav";
        const auto m = p.get<std::string>("mode");
        if (m == "none")
            e.nav.mode = nav_goal_t::MODE_NONE;
        else if (m == "direction")
            e.nav.mode = nav_goal_t::MODE_DIRECTION;
        else if (m == "door")
            e.nav.mode = nav_goal_t::MODE_DOOR;
        else if (m == "destination")
            e.nav.mode = nav_goal_t::MODE_DESTINATION;
        else
            p.fail("mode", "unknown mode '" + m + "' (none, direction, door, destination)");
        e.nav.heading_rad = p.getInRange("heading_rad", 0.0, -7.0, 7.0);
        e.nav.door_y_m = p.getInRange("door_y_m", 0.0, -100.0, 100.0);
        e.nav.door_gain = p.getInRange("door_gain", 0.8, 0.0, 10.0);
        e.nav.target_x_m = p.getInRange("target_x_m", 0.0, -1000.0, 1000.0);
        e.nav.target_y_m = p.getInRange("target_y_m", 0.0, -1000.0, 1000.0);
        e.nav.speed_m_s = p.getInRange("speed_m_s", 0.1, 0.0, 2.0);
    }
    if (kinds != 1) {
        c.fail("t",
               "each event needs exactly one of walk, stop, push, terrain, ground, estop, "
               "imu_errors, trunk_hold, trunk_move, calibrate, nav");
    }
    return e;
}

// The scenario as loaded: its events in time order.
struct Script {
    std::string name;
    double duration_s = 0.0;  // 0: no end
    bool send_walk_cmd = true;
    double end_after_fall_s = -1.0;  // < 0: the run does not end on a fall
    std::vector<Event> events;
};

Script loadScript(const std::string& path) {
    auto sc = common::Config::loadFile(path);
    Script s;
    s.name = sc.get<std::string>("name");
    s.duration_s = sc.getInRange("duration_s", 0.0, 1e6);
    s.send_walk_cmd = sc.get<bool>("walk_cmd", true);
    s.end_after_fall_s =
        sc.has("end_after_fall_s") ? sc.getInRange("end_after_fall_s", 0.0, 1e6) : -1.0;
    for (const auto& item : sc.sectionList("events")) {
        s.events.push_back(parseEvent(item));
        const Event& e = s.events.back();
        if (e.kind == "walk" && !s.send_walk_cmd)
            item.fail("t", "a walk/stop event needs walk_cmd: true (the scenario's WALK_CMD)");
        if (e.kind == "sim" && e.sim.command == sim_control_t::TRUNK_HOLD && e.sim.duration_s > 0) {
            Event arrive = e;  // trunk_move: hold still at the target on arrival
            arrive.t_us = e.t_us + static_cast<int64_t>(std::llround(e.sim.duration_s * 1e6));
            arrive.sim.duration_s = 0.0;
            s.events.push_back(arrive);
        }
    }
    sc.finish();
    std::stable_sort(s.events.begin(), s.events.end(),
                     [](const Event& a, const Event& b) { return a.t_us < b.t_us; });
    return s;
}

class Scenario : public node::Process {
  public:
    Scenario(node::Node& n, Script script) : node_(n), script_(std::move(script)) {
        if (script_.end_after_fall_s >= 0.0)
            n.subscribe<sim_truth_t>("SIM_TRUTH",
                                     [this](const sim_truth_t& m) { fallen_ |= m.fallen; });
        walk_.walk = false;
        walk_.source = "scenario:" + script_.name;
    }

    void tick(int64_t now) override {
        const char* name = script_.name.c_str();
        if (start_us_ < 0) start_us_ = now;
        const int64_t t = now - start_us_;
        auto& events = script_.events;
        for (; next_ < events.size() && events[next_].t_us <= t; ++next_) {
            auto& e = events[next_];
            std::fprintf(stderr, "scenario %s: t=%.3f s %s\n", name, t * 1e-6, e.kind.c_str());
            if (e.kind == "walk") {
                walk_.walk = e.walk.walk;
                walk_.vx_m_s = e.walk.vx_m_s;
                walk_.vy_m_s = e.walk.vy_m_s;
                walk_.wz_rad_s = e.walk.wz_rad_s;
            } else if (e.kind == "sim") {
                e.sim.utime = now;
                node_.publish("SIM_CONTROL", e.sim);
            } else if (e.kind == "calib") {
                e.calib.utime = now;
                node_.publish("CALIB_CMD", e.calib);
            } else if (e.kind == "nav") {
                e.nav.utime = now;
                node_.publish("NAV_GOAL", e.nav);
            } else if (e.kind == "estop") {
                e.estop.utime = now;
                e.estop.source = "scenario:" + script_.name;
                node_.publish("ESTOP", e.estop);
            }
        }
        walk_.utime = now;
        if (script_.send_walk_cmd) node_.publish("WALK_CMD", walk_);
        if (script_.duration_s != 0.0 && t >= static_cast<int64_t>(script_.duration_s * 1e6)) {
            std::fprintf(stderr, "scenario %s: done at t=%.3f s\n", name, t * 1e-6);
            node_.stop();
        }
        if (fallen_ && fall_t_us_ < 0) {
            fall_t_us_ = t;
            std::fprintf(stderr, "scenario %s: robot fell at t=%.3f s, ending in %.2f s\n", name,
                         t * 1e-6, script_.end_after_fall_s);
        }
        if (fall_t_us_ >= 0 &&
            t >= fall_t_us_ + static_cast<int64_t>(script_.end_after_fall_s * 1e6)) {
            std::fprintf(stderr, "scenario %s: ended after the fall at t=%.3f s\n", name, t * 1e-6);
            node_.stop();
        }
    }

  private:
    node::Node& node_;
    Script script_;
    bool fallen_ = false;
    int64_t fall_t_us_ = -1;
    int64_t start_us_ = -1;
    std::size_t next_ = 0;
    walk_cmd_t walk_{};
};

}  // namespace

void addScenarioOptions(CLI::App& app, ScenarioCommandLine& cl) {
    app.add_option("--scenario", cl.scenario_path, "scenario YAML (config/scenarios/)")->required();
}

node::ProcessSpec scenarioSpec(const node::ProcessArgs& args, const ScenarioCommandLine& cl) {
    const std::string name = "scenario";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    cfg.finish();
    Script script = loadScript(cl.scenario_path);
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [script](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<Scenario>(n, script);
            }};
}

}  // namespace stride::processes
