#include "stride/scenario/script.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "stride/common/params.hpp"

namespace stride::scenario {
namespace {

int64_t toMicroseconds(double s) {
    return static_cast<int64_t>(std::llround(s * 1e6));
}

// Keys a kind needs although its struct has a default (the default is only the member's value).
void require(const common::Config& c, std::initializer_list<const char*> keys) {
    for (const char* k : keys)
        if (!c.has(k)) c.fail(k, "missing required key");
}

// The kinds by key, in the order the error message lists them.
struct KindKey {
    const char* key;
    Event::Kind kind;
};
constexpr KindKey kKinds[] = {
    {"walk", Event::Kind::kWalk},
    {"stop", Event::Kind::kWalk},
    {"push", Event::Kind::kPush},
    {"terrain", Event::Kind::kTerrain},
    {"ground", Event::Kind::kGround},
    {"estop", Event::Kind::kEstop},
    {"imu_errors", Event::Kind::kImuErrors},
    {"trunk_hold", Event::Kind::kTrunkHold},
    {"trunk_move", Event::Kind::kTrunkMove},
    {"calibrate", Event::Kind::kCalibrate},
    {"nav", Event::Kind::kNav},
};

void readKind(const std::string& key, const common::Config& c, Event& e) {
    switch (e.kind) {
        case Event::Kind::kWalk:
            // A stop has no keys: standing, zero velocities.
            e.walk = key == "walk" ? common::readParams<WalkEvent>(c) : WalkEvent{false};
            break;
        case Event::Kind::kPush:
            require(c, {"force_n"});
            e.push = common::readParams<PushEvent>(c);
            break;
        case Event::Kind::kTerrain:
            e.terrain = common::readParams<TerrainEvent>(c);
            break;
        case Event::Kind::kGround:
            require(c, {"model"});
            e.ground = common::readParams<GroundEvent>(c);
            break;
        case Event::Kind::kEstop:
            e.estop = common::readParams<EstopEvent>(c);
            break;
        case Event::Kind::kImuErrors:
            e.imu_errors = common::readParams<ImuErrorsEvent>(c);
            break;
        case Event::Kind::kTrunkHold:
            e.trunk_hold = common::readParams<TrunkHoldEvent>(c);
            break;
        case Event::Kind::kTrunkMove:
            e.trunk_move = common::readParams<TrunkMoveEvent>(c);
            break;
        case Event::Kind::kCalibrate:
            require(c, {"kind"});
            e.calibrate = common::readParams<CalibrateEvent>(c);
            break;
        case Event::Kind::kNav:
            require(c, {"mode"});
            e.nav = common::readParams<NavEvent>(c);
            break;
    }
}

}  // namespace

const char* kindName(Event::Kind k) {
    for (const auto& kk : kKinds)
        if (kk.kind == k) return kk.key;
    return "?";
}

Event parseEvent(const common::Config& item) {
    Event e;
    e.t_us = toMicroseconds(item.getInRange("t", 0.0, 1e6));
    int kinds = 0;
    for (const auto& kk : kKinds) {
        if (!item.has(kk.key)) continue;
        ++kinds;
        e.kind = kk.kind;
        // `stop:` and `stop: {}` alike; finish() rejects any key in a stop.
        readKind(kk.key, item.optionalSection(kk.key), e);
    }
    if (kinds != 1) {
        std::string all;
        for (const auto& kk : kKinds) all += (all.empty() ? "" : ", ") + std::string(kk.key);
        item.fail("t", "each event needs exactly one of " + all);
    }
    return e;
}

Script parseScript(const common::Config& root) {
    Script s;
    require(root, {"name", "duration_s"});
    s.params = common::readParams<ScriptParams>(root);
    for (const auto& item : root.sectionList("events")) {
        s.events.push_back(parseEvent(item));
        const Event& e = s.events.back();
        if (e.kind == Event::Kind::kWalk && !s.params.walk_cmd)
            item.fail("t", "a walk/stop event needs walk_cmd: true (the scenario's WALK_CMD)");
        if (e.kind == Event::Kind::kTrunkMove) {
            // Hold still at the target on arrival.
            Event arrive;
            arrive.kind = Event::Kind::kTrunkHold;
            arrive.t_us = e.t_us + toMicroseconds(e.trunk_move.duration_s);
            arrive.trunk_hold.enable = true;
            arrive.trunk_hold.pos_m = e.trunk_move.pos_m;
            arrive.trunk_hold.rpy_rad = e.trunk_move.rpy_rad;
            s.events.push_back(arrive);
        }
    }
    root.finish();
    std::stable_sort(s.events.begin(), s.events.end(),
                     [](const Event& a, const Event& b) { return a.t_us < b.t_us; });
    return s;
}

}  // namespace stride::scenario
