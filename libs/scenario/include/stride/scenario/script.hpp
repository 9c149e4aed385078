#pragma once
// A scenario script: name, duration_s, events (a list of {t: s, <kind>: {...}}; kinds: walk, stop,
// push, terrain, ground {model: rigid|soft}, estop {stop: bool}, imu_errors, trunk_hold,
// trunk_move, calibrate, nav), and optionally end_after_fall_s: end the run that long after the
// robot first fell (an on/off test needs the fall, not the minutes of a robot lying on the floor),
// and walk_cmd: false, for an operator at the wheel (tools/stride teleop): the player sends no
// walk command of its own, which would override the operator's. duration_s: 0 means no end.
//
// Every event kind is a params struct (one declaration per key, common/params.hpp); the wire
// messages they become are processes/scenario's business.

#include <cstdint>
#include <string>
#include <vector>

#include "stride/common/config.hpp"

namespace stride::scenario {

/// walk {vx_m_s, vy_m_s, wz_rad_s}; stop is a walk event with walk = false.
struct WalkEvent {
    bool walk = true;
    double vx_m_s = 0.0;
    double vy_m_s = 0.0;
    double wz_rad_s = 0.0;
    template <class V>
    void describe(V& v) {
        v.param("vx_m_s", vx_m_s, {-2.0, 2.0}, "m/s", "forward velocity");
        v.param("vy_m_s", vy_m_s, {-2.0, 2.0}, "m/s", "leftward velocity");
        v.param("wz_rad_s", wz_rad_s, {-5.0, 5.0}, "rad/s", "yaw rate");
    }
};

/// push: an external force on a link for duration_s (force_n is required).
struct PushEvent {
    std::string link = "trunk";
    std::vector<double> force_n = {0.0, 0.0, 0.0};
    std::vector<double> point_m = {0.0, 0.0, 0.0};
    double duration_s = 0.1;
    template <class V>
    void describe(V& v) {
        v.text("link", link, "the pushed link");
        v.vector("force_n", force_n, {-1e4, 1e4}, "N", "force, world frame");
        v.vector("point_m", point_m, {-10.0, 10.0}, "m", "point of application, link frame");
        v.param("duration_s", duration_s, {0.0, 60.0}, "s", "how long the force acts");
    }
};

/// terrain: a step and a slope of the ground.
struct TerrainEvent {
    double step_height_m = 0.0;
    double step_x_m = 0.0;
    double slope_rad = 0.0;
    template <class V>
    void describe(V& v) {
        v.param("step_height_m", step_height_m, {-0.2, 0.2}, "m", "height of the step");
        v.param("step_x_m", step_x_m, {-100.0, 100.0}, "m", "where the step is");
        v.param("slope_rad", slope_rad, {-0.5, 0.5}, "rad", "ground slope");
    }
};

/// ground: the simulator's contact model from here on (steering paper §6.2 rigid, §6.3 soft; the
/// soft ground's stiffness and damping are sim.contact.soft). `model` is required.
struct GroundEvent {
    enum class Model { kRigid, kSoft };
    Model model = Model::kRigid;
    template <class V>
    void describe(V& v) {
        v.choice("model", model, {{"rigid", Model::kRigid}, {"soft", Model::kSoft}},
                 "ground contact model");
    }
};

/// estop: servo_driver's safe state (position servos hold, torque drives damp) until a release
/// ({stop: false}).
struct EstopEvent {
    bool stop = true;
    template <class V>
    void describe(V& v) {
        v.flag("stop", stop, "true: stop, false: release");
    }
};

/// imu_errors: the simulated IMU's gyro bias, scale and temperature.
struct ImuErrorsEvent {
    std::vector<double> gyro_bias_rad_s = {0.0, 0.0, 0.0};
    std::vector<double> gyro_scale = {1.0, 1.0, 1.0};
    double temperature_c = 35.0;
    template <class V>
    void describe(V& v) {
        v.vector("gyro_bias_rad_s", gyro_bias_rad_s, {-10.0, 10.0}, "rad/s", "gyro bias");
        v.vector("gyro_scale", gyro_scale, {0.0, 10.0}, "1", "gyro scale factor");
        v.param("temperature_c", temperature_c, {-40.0, 120.0}, "degC", "IMU temperature");
    }
};

/// trunk_hold: holds the trunk at a pose (enable: false lets it go).
struct TrunkHoldEvent {
    bool enable = true;
    std::vector<double> pos_m = {0.0, 0.0, 0.5};
    std::vector<double> rpy_rad = {0.0, 0.0, 0.0};
    template <class V>
    void describe(V& v) {
        v.flag("enable", enable, "hold (false: release)");
        v.vector("pos_m", pos_m, {-1e3, 1e3}, "m", "trunk position, world frame");
        v.vector("rpy_rad", rpy_rad, {-50.0, 50.0}, "rad", "trunk roll, pitch, yaw");
    }
};

/// trunk_move: moves the held trunk to a pose at constant rate over duration_s (the IMU sees the
/// motion); the script adds an arrival trunk_hold at t + duration_s.
struct TrunkMoveEvent {
    std::vector<double> pos_m = {0.0, 0.0, 0.6};
    std::vector<double> rpy_rad = {0.0, 0.0, 0.0};
    double duration_s = 1.0;
    template <class V>
    void describe(V& v) {
        v.vector("pos_m", pos_m, {-1e3, 1e3}, "m", "target trunk position, world frame");
        v.vector("rpy_rad", rpy_rad, {-50.0, 50.0}, "rad", "target trunk roll, pitch, yaw");
        v.param("duration_s", duration_s, {0.01, 600.0}, "s", "time to get there");
    }
};

/// calibrate: a calibration command to the estimator (`kind` is required). The kinds' values are
/// CALIB_CMD's (calib_cmd_t).
struct CalibrateEvent {
    enum class Kind {
        kGyroScaleLow = 1,
        kGyroScaleHigh = 2,
        kOrientationOffset = 3,
        kGyroBias = 4
    };
    Kind kind = Kind::kGyroBias;
    double duration_s = 5.0;
    double reference_angle_rad = 0.0;
    template <class V>
    void describe(V& v) {
        v.choice("kind", kind,
                 {{"gyro_scale_low", Kind::kGyroScaleLow},
                  {"gyro_scale_high", Kind::kGyroScaleHigh},
                  {"orientation_offset", Kind::kOrientationOffset},
                  {"gyro_bias", Kind::kGyroBias}},
                 "which calibration");
        v.param("duration_s", duration_s, {0.1, 600.0}, "s", "how long it measures");
        v.param("reference_angle_rad", reference_angle_rad, {-100.0, 100.0}, "rad",
                "the true angle turned (gyro scale)");
    }
};

/// nav: a navigation goal (`mode` is required). The modes' values are NAV_GOAL's (nav_goal_t).
struct NavEvent {
    enum class Mode { kNone = 0, kDirection = 1, kDoor = 2, kDestination = 3 };
    Mode mode = Mode::kNone;
    double heading_rad = 0.0;
    double door_y_m = 0.0;
    double door_gain = 0.8;
    double target_x_m = 0.0;
    double target_y_m = 0.0;
    double speed_m_s = 0.1;
    template <class V>
    void describe(V& v) {
        v.choice("mode", mode,
                 {{"none", Mode::kNone},
                  {"direction", Mode::kDirection},
                  {"door", Mode::kDoor},
                  {"destination", Mode::kDestination}},
                 "what the goal is");
        v.param("heading_rad", heading_rad, {-7.0, 7.0}, "rad", "direction: the heading");
        v.param("door_y_m", door_y_m, {-100.0, 100.0}, "m", "door: its lateral position");
        v.param("door_gain", door_gain, {0.0, 10.0}, "1", "door: steering gain");
        v.param("target_x_m", target_x_m, {-1000.0, 1000.0}, "m", "destination x");
        v.param("target_y_m", target_y_m, {-1000.0, 1000.0}, "m", "destination y");
        v.param("speed_m_s", speed_m_s, {0.0, 2.0}, "m/s", "walking speed");
    }
};

/// One event of the script: its time and its kind (exactly one of the kind structs is meant).
struct Event {
    enum class Kind {
        kWalk,
        kPush,
        kTerrain,
        kGround,
        kEstop,
        kImuErrors,
        kTrunkHold,
        kTrunkMove,
        kCalibrate,
        kNav
    };
    int64_t t_us = 0;
    Kind kind = Kind::kWalk;
    WalkEvent walk;
    PushEvent push;
    TerrainEvent terrain;
    GroundEvent ground;
    EstopEvent estop;
    ImuErrorsEvent imu_errors;
    TrunkHoldEvent trunk_hold;
    TrunkMoveEvent trunk_move;
    CalibrateEvent calibrate;
    NavEvent nav;
};

/// The kind's key in a scenario file ("walk", "push", ...; a stop is a walk).
const char* kindName(Event::Kind k);

/// The script's header keys.
struct ScriptParams {
    std::string name;
    double duration_s = 0.0;  ///< 0: no end
    bool walk_cmd = true;
    double end_after_fall_s = -1.0;  ///< < 0: the run does not end on a fall
    template <class V>
    void describe(V& v) {
        v.text("name", name, "the scenario's name (required)");
        v.param("duration_s", duration_s, {0.0, 1e6}, "s", "length of the run, 0: no end");
        v.flag("walk_cmd", walk_cmd, "the player sends the walk command");
        v.param("end_after_fall_s", end_after_fall_s, {-1.0, 1e6}, "s",
                "end the run this long after a fall (< 0: never)");
    }
};

/// The scenario as loaded: its events in time order (trunk_move's arrival hold included).
struct Script {
    ScriptParams params;
    std::vector<Event> events;
};

/// One event from its config item; throws common::ConfigError (key named) unless it has exactly
/// one kind and every value is in range.
Event parseEvent(const common::Config& item);

/// The script from a scenario file's root section (Config::finish() is called: a misspelt key is
/// an error). A walk/stop event needs walk_cmd: true.
Script parseScript(const common::Config& root);

}  // namespace stride::scenario
