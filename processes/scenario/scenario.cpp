// scenario (stride_proc_scenario): plays a timed script of operator and world events (walking
// commands, pushes, terrain, IMU errors, calibration commands) on the group's clock, then exits,
// which ends the run. In lockstep it is a participant like any process, so events land on the same
// simulated instant in every run. The script and its timeline are stride::scenario (libs/scenario:
// the file format is in script.hpp); this class turns its events into messages: WALK_CMD (unless
// walk_cmd: false), SIM_CONTROL, CALIB_CMD, NAV_GOAL, ESTOP; SIM_TRUTH's `fallen` for
// end_after_fall_s.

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
#include "stride/scenario/player.hpp"

namespace stride::processes {
namespace {

using scenario::Event;

void copy3(const std::vector<double>& v, double* out) {
    std::copy(v.begin(), v.end(), out);
}

sim_control_t simControl(const Event& e) {
    sim_control_t m{};
    switch (e.kind) {
        case Event::Kind::kPush:
            m.command = sim_control_t::PUSH;
            m.link = e.push.link;
            copy3(e.push.force_n, m.force_n);
            copy3(e.push.point_m, m.point_m);
            m.duration_s = e.push.duration_s;
            break;
        case Event::Kind::kTerrain:
            m.command = sim_control_t::TERRAIN;
            m.step_height_m = e.terrain.step_height_m;
            m.step_x_m = e.terrain.step_x_m;
            m.slope_rad = e.terrain.slope_rad;
            break;
        case Event::Kind::kGround:
            m.command = sim_control_t::GROUND;
            m.ground_model = e.ground.model == scenario::GroundEvent::Model::kSoft
                                 ? sim_control_t::GROUND_SOFT
                                 : sim_control_t::GROUND_RIGID;
            break;
        case Event::Kind::kImuErrors:
            m.command = sim_control_t::IMU_ERRORS;
            copy3(e.imu_errors.gyro_bias_rad_s, m.gyro_bias_rad_s);
            copy3(e.imu_errors.gyro_scale, m.gyro_scale);
            m.temperature_c = e.imu_errors.temperature_c;
            break;
        case Event::Kind::kTrunkHold:
            m.command = sim_control_t::TRUNK_HOLD;
            m.enable = e.trunk_hold.enable;
            copy3(e.trunk_hold.pos_m, m.hold_pos_m);
            copy3(e.trunk_hold.rpy_rad, m.hold_rpy_rad);
            break;
        case Event::Kind::kTrunkMove:
            m.command = sim_control_t::TRUNK_HOLD;
            m.enable = true;
            copy3(e.trunk_move.pos_m, m.hold_pos_m);
            copy3(e.trunk_move.rpy_rad, m.hold_rpy_rad);
            m.duration_s = e.trunk_move.duration_s;
            break;
        default:
            break;
    }
    return m;
}

// The script's enumerations carry the wire values.
template <class E>
constexpr int8_t wire(E e) {
    return static_cast<int8_t>(e);
}
using CalibKind = scenario::CalibrateEvent::Kind;
using NavMode = scenario::NavEvent::Mode;
static_assert(wire(CalibKind::kGyroScaleLow) == calib_cmd_t::GYRO_SCALE_LOW &&
              wire(CalibKind::kGyroScaleHigh) == calib_cmd_t::GYRO_SCALE_HIGH &&
              wire(CalibKind::kOrientationOffset) == calib_cmd_t::ORIENTATION_OFFSET &&
              wire(CalibKind::kGyroBias) == calib_cmd_t::GYRO_BIAS);
static_assert(wire(NavMode::kNone) == nav_goal_t::MODE_NONE &&
              wire(NavMode::kDirection) == nav_goal_t::MODE_DIRECTION &&
              wire(NavMode::kDoor) == nav_goal_t::MODE_DOOR &&
              wire(NavMode::kDestination) == nav_goal_t::MODE_DESTINATION);

class Scenario : public node::Process {
  public:
    Scenario(node::Node& n, scenario::Script script)
        : node_(n), name_(script.params.name), player_(std::move(script)) {
        if (player_.script().params.end_after_fall_s >= 0.0)
            n.subscribe<sim_truth_t>("SIM_TRUTH",
                                     [this](const sim_truth_t& m) { fallen_ |= m.fallen; });
        walk_.walk = false;
        walk_.source = "scenario:" + name_;
    }

    void tick(int64_t now) override {
        const auto& out = player_.step({now, fallen_});
        const double t_s = out.t_us * 1e-6;
        for (const Event& e : out.due) {
            std::fprintf(stderr, "scenario %s: t=%.3f s %s\n", name_.c_str(), t_s,
                         scenario::kindName(e.kind));
            publish(e, now);
        }
        walk_.walk = out.walk.walk;
        walk_.vx_m_s = out.walk.vx_m_s;
        walk_.vy_m_s = out.walk.vy_m_s;
        walk_.wz_rad_s = out.walk.wz_rad_s;
        walk_.utime = now;
        if (player_.script().params.walk_cmd) node_.publish("WALK_CMD", walk_);
        if (out.fall_noticed)
            std::fprintf(stderr, "scenario %s: robot fell at t=%.3f s, ending in %.2f s\n",
                         name_.c_str(), t_s, player_.script().params.end_after_fall_s);
        if (out.done) {
            std::fprintf(stderr, "scenario %s: %s at t=%.3f s\n", name_.c_str(),
                         out.done_after_fall ? "ended after the fall" : "done", t_s);
            node_.stop();
        }
    }

  private:
    void publish(const Event& e, int64_t now) {
        switch (e.kind) {
            case Event::Kind::kWalk:
                break;  // in the next WALK_CMD
            case Event::Kind::kCalibrate: {
                const auto& c = e.calibrate;
                node_.publish("CALIB_CMD",
                              calib_cmd_t{.utime = now,
                                          .kind = wire(c.kind),
                                          .duration_s = c.duration_s,
                                          .reference_angle_rad = c.reference_angle_rad});
                break;
            }
            case Event::Kind::kNav: {
                const auto& g = e.nav;
                node_.publish("NAV_GOAL", nav_goal_t{.utime = now,
                                                     .mode = wire(g.mode),
                                                     .heading_rad = g.heading_rad,
                                                     .door_y_m = g.door_y_m,
                                                     .door_gain = g.door_gain,
                                                     .target_x_m = g.target_x_m,
                                                     .target_y_m = g.target_y_m,
                                                     .speed_m_s = g.speed_m_s});
                break;
            }
            case Event::Kind::kEstop: {
                estop_t m{};
                m.utime = now;
                m.stop = e.estop.stop;
                m.source = "scenario:" + name_;
                node_.publish("ESTOP", m);
                break;
            }
            default: {
                auto m = simControl(e);
                m.utime = now;
                node_.publish("SIM_CONTROL", m);
            }
        }
    }

    node::Node& node_;
    const std::string name_;
    scenario::Player player_;
    bool fallen_ = false;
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
    auto script = scenario::parseScript(common::Config::loadFile(cl.scenario_path));
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [script](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<Scenario>(n, script);
            }};
}

}  // namespace stride::processes
