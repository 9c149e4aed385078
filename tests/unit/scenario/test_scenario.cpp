#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "stride/scenario/player.hpp"
#include "stride/scenario/script.hpp"

using stride::common::Config;
using stride::common::ConfigError;
using namespace stride::scenario;

namespace {

Script script(const std::string& events, const std::string& header = "name: s\nduration_s: 10\n") {
    return parseScript(Config::fromString(header + "events:\n" + events, "s.yaml"));
}

// The ConfigError text of a script, "" if it loads.
std::string error(const std::string& events,
                  const std::string& header = "name: s\nduration_s: 10\n") {
    try {
        script(events, header);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ScenarioScript, EveryShippedScenarioLoads) {
    int files = 0;
    for (const auto& f : std::filesystem::directory_iterator(std::string(STRIDE_SOURCE_DIR) +
                                                             "/config/scenarios")) {
        if (f.path().extension() != ".yaml") continue;
        ++files;
        EXPECT_NO_THROW(parseScript(Config::loadFile(f.path().string()))) << f.path();
    }
    EXPECT_GT(files, 10);
}

TEST(ScenarioScript, EachKindReadsItsKeysAndTheStructDefaults) {
    const auto s = script(
        "  - {t: 0.5, walk: {vx_m_s: 0.2, wz_rad_s: -0.3}}\n"
        "  - {t: 1.0, stop: {}}\n"
        "  - {t: 1.5, push: {force_n: [25, 0, 0]}}\n"
        "  - {t: 2.0, terrain: {slope_rad: 0.1}}\n"
        "  - {t: 2.5, ground: {model: soft}}\n"
        "  - {t: 3.0, estop: {}}\n"
        "  - {t: 3.5, imu_errors: {temperature_c: 25}}\n"
        "  - {t: 4.0, trunk_hold: {enable: false}}\n"
        "  - {t: 4.5, calibrate: {kind: gyro_scale_high, duration_s: 14}}\n"
        "  - {t: 5.0, nav: {mode: door, door_y_m: 1.5}}\n");
    ASSERT_EQ(s.events.size(), 10u);
    const auto& e = s.events;
    EXPECT_EQ(e[0].t_us, 500000);
    EXPECT_EQ(e[0].kind, Event::Kind::kWalk);
    EXPECT_TRUE(e[0].walk.walk);
    EXPECT_DOUBLE_EQ(e[0].walk.vx_m_s, 0.2);
    EXPECT_DOUBLE_EQ(e[0].walk.vy_m_s, 0.0);
    EXPECT_DOUBLE_EQ(e[0].walk.wz_rad_s, -0.3);
    EXPECT_EQ(e[1].kind, Event::Kind::kWalk);
    EXPECT_FALSE(e[1].walk.walk);
    EXPECT_EQ(e[2].push.link, "trunk");
    EXPECT_DOUBLE_EQ(e[2].push.force_n[0], 25.0);
    EXPECT_DOUBLE_EQ(e[2].push.duration_s, 0.1);
    EXPECT_DOUBLE_EQ(e[3].terrain.slope_rad, 0.1);
    EXPECT_EQ(e[4].ground.model, GroundEvent::Model::kSoft);
    EXPECT_TRUE(e[5].estop.stop);
    EXPECT_DOUBLE_EQ(e[6].imu_errors.temperature_c, 25.0);
    EXPECT_DOUBLE_EQ(e[6].imu_errors.gyro_scale[2], 1.0);
    EXPECT_FALSE(e[7].trunk_hold.enable);
    EXPECT_DOUBLE_EQ(e[7].trunk_hold.pos_m[2], 0.5);
    EXPECT_EQ(e[8].calibrate.kind, CalibrateEvent::Kind::kGyroScaleHigh);
    EXPECT_DOUBLE_EQ(e[8].calibrate.duration_s, 14.0);
    EXPECT_EQ(e[9].nav.mode, NavEvent::Mode::kDoor);
    EXPECT_DOUBLE_EQ(e[9].nav.door_gain, 0.8);
    EXPECT_DOUBLE_EQ(s.params.duration_s, 10.0);
    EXPECT_TRUE(s.params.walk_cmd);
    EXPECT_LT(s.params.end_after_fall_s, 0.0);
}

TEST(ScenarioScript, BadEventsAreRefusedWithTheKeyNamed) {
    const std::pair<const char*, const char*> cases[] = {
        {"  - {t: 1, walk: {vx_m_s: 3}}\n", "vx_m_s"},
        {"  - {t: 1, walk: {wz_rad_s: -6}}\n", "wz_rad_s"},
        {"  - {t: 1, walk: {vx: 0.1}}\n", "vx"},
        {"  - {t: 1, stop: {vx_m_s: 0.1}}\n", "vx_m_s"},
        {"  - {t: -1, stop: {}}\n", "t"},
        {"  - {stop: {}}\n", "t"},
        {"  - {t: 1}\n", "exactly one of"},
        {"  - {t: 1, stop: {}, walk: {}}\n", "exactly one of"},
        {"  - {t: 1, push: {}}\n", "force_n"},
        {"  - {t: 1, push: {force_n: [1, 2]}}\n", "force_n"},
        {"  - {t: 1, push: {force_n: [1, 2, 3], duration_s: 61}}\n", "duration_s"},
        {"  - {t: 1, terrain: {step_height_m: 0.3}}\n", "step_height_m"},
        {"  - {t: 1, ground: {}}\n", "model"},
        {"  - {t: 1, ground: {model: ice}}\n", "rigid, soft"},
        {"  - {t: 1, imu_errors: {temperature_c: 200}}\n", "temperature_c"},
        {"  - {t: 1, trunk_move: {duration_s: 0}}\n", "duration_s"},
        {"  - {t: 1, calibrate: {duration_s: 5}}\n", "kind"},
        {"  - {t: 1, calibrate: {kind: gyro}}\n", "gyro_scale_low, gyro_scale_high"},
        {"  - {t: 1, nav: {mode: fly}}\n", "none, direction, door, destination"},
        {"  - {t: 1, nav: {mode: direction, heading_rad: 8}}\n", "heading_rad"},
        {"  - {t: 1, estop: {stop: maybe}}\n", "stop"},
    };
    for (const auto& [events, key] : cases) {
        const auto why = error(events);
        EXPECT_NE(why.find(key), std::string::npos) << events << " -> '" << why << "'";
    }
    EXPECT_NE(error("  - {t: 1, stop: {}}\n", "duration_s: 10\n").find("name"), std::string::npos);
    EXPECT_NE(error("  - {t: 1, stop: {}}\n", "name: s\n").find("duration_s"), std::string::npos);
    EXPECT_NE(error("  - {t: 1, stop: {}}\n", "name: s\nduration_s: 10\nwalk_cmd: false\n")
                  .find("walk_cmd"),
              std::string::npos);
    EXPECT_NE(error("  - {t: 1, stop: {}}\n", "name: s\nduration_s: 10\nduraton_s: 1\n")
                  .find("duraton_s"),
              std::string::npos);
    EXPECT_EQ(error("  - {t: 1, push: {force_n: [0, 0, 1]}}\n",
                    "name: s\nduration_s: 1\n"
                    "walk_cmd: false\n"),
              "");
}

TEST(ScenarioScript, EventsAreInTimeOrderAndATrunkMoveAddsItsArrivalHold) {
    const auto s = script(
        "  - {t: 3.0, stop: {}}\n"
        "  - {t: 1.0, trunk_move: {pos_m: [0, 0, 0.7], rpy_rad: [0, 0.4, 0], duration_s: 4}}\n"
        "  - {t: 3.0, estop: {stop: true}}\n"
        "  - {t: 0.0, walk: {vx_m_s: 0.1}}\n");
    ASSERT_EQ(s.events.size(), 5u);
    const Event::Kind order[] = {Event::Kind::kWalk, Event::Kind::kTrunkMove, Event::Kind::kWalk,
                                 Event::Kind::kEstop, Event::Kind::kTrunkHold};
    const int64_t t_us[] = {0, 1000000, 3000000, 3000000, 5000000};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(s.events[i].kind, order[i]) << i;
        EXPECT_EQ(s.events[i].t_us, t_us[i]) << i;
    }
    const auto& arrive = s.events[4].trunk_hold;
    EXPECT_TRUE(arrive.enable);
    EXPECT_DOUBLE_EQ(arrive.pos_m[2], 0.7);
    EXPECT_DOUBLE_EQ(arrive.rpy_rad[1], 0.4);
}

TEST(ScenarioPlayer, EventsComeDueAtTheirTimeFromTheFirstStepAndTheWalkCommandHolds) {
    Player p(
        script("  - {t: 0.0, walk: {vx_m_s: 0.1}}\n"
               "  - {t: 0.02, push: {force_n: [1, 0, 0]}}\n"
               "  - {t: 0.02, terrain: {}}\n"
               "  - {t: 0.05, stop: {}}\n",
               "name: s\nduration_s: 0.08\n"));
    const int64_t start_us = 7000000;  // the group's clock need not start at 0
    std::vector<std::vector<Event::Kind>> due;
    std::vector<double> vx;
    std::vector<bool> done;
    for (int k = 0; k <= 9; ++k) {  // 10 ms ticks
        const auto& out = p.step({start_us + k * 10000, false});
        EXPECT_EQ(out.t_us, k * 10000);
        std::vector<Event::Kind> kinds;
        for (const auto& e : out.due) kinds.push_back(e.kind);
        due.push_back(kinds);
        vx.push_back(out.walk.walk ? out.walk.vx_m_s : 0.0);
        done.push_back(out.done);
        EXPECT_FALSE(out.done_after_fall);
    }
    EXPECT_EQ(due[0], std::vector<Event::Kind>{Event::Kind::kWalk});
    EXPECT_TRUE(due[1].empty());
    EXPECT_EQ(due[2], (std::vector<Event::Kind>{Event::Kind::kPush, Event::Kind::kTerrain}));
    EXPECT_EQ(due[5], std::vector<Event::Kind>{Event::Kind::kWalk});
    for (int k = 0; k <= 9; ++k) {
        EXPECT_DOUBLE_EQ(vx[k], k < 5 ? 0.1 : 0.0) << k;
        EXPECT_EQ(done[k], k >= 8) << k;
    }
}

TEST(ScenarioPlayer, AFallEndsTheRunAfterEndAfterFallOnlyWhenItIsSet) {
    for (const double after_s : {-1.0, 0.0, 0.03}) {
        Player p(script("  - {t: 0.0, stop: {}}\n", "name: s\nduration_s: 0\nend_after_fall_s: " +
                                                        std::to_string(after_s) + "\n"));
        int noticed = 0;
        int first_done = -1;
        for (int k = 0; k < 100; ++k) {
            const bool fallen = k >= 10 && k % 2 == 0;  // SIM_TRUTH may flicker: the first counts
            const auto& out = p.step({k * 10000, fallen});
            noticed += out.fall_noticed;
            if (out.done && first_done < 0) {
                first_done = k;
                EXPECT_TRUE(out.done_after_fall);
            }
        }
        if (after_s < 0.0) {
            EXPECT_EQ(noticed, 0);
            EXPECT_EQ(first_done, -1) << "duration_s 0 and no fall end: the run never ends";
        } else {
            EXPECT_EQ(noticed, 1) << after_s;
            EXPECT_EQ(first_done, 10 + static_cast<int>(std::lround(after_s / 0.01))) << after_s;
        }
    }
}
