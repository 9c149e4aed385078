// walking_control.feedback.* -> FusedAngleFeedbackParams: defaults, every mechanism's section,
// the K_a entries by name, and errors naming the key; the shipped config parses.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "feedback_config.hpp"
#include "stride/common/params.hpp"

namespace sc = stride::common;
namespace sg = stride::gait;
namespace wc = stride::walking_control;

namespace {
std::string error(const std::string& yaml) {
    try {
        const auto c = sc::Config::fromString(yaml, "f.yaml");
        wc::feedbackParams(c);
        c.finish();
    } catch (const sc::ConfigError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST(FeedbackConfig, EmptySectionGivesTheLibraryDefaults) {
    const auto c = sc::Config::fromString("{}", "f.yaml");
    const auto p = wc::feedbackParams(c);
    const sg::FusedAngleFeedbackParams d;
    EXPECT_EQ(p.proportional.gain_sag, d.proportional.gain_sag);
    EXPECT_EQ(p.timing.gain_slow_down, d.timing.gain_slow_down);
    EXPECT_EQ(p.actions.gains, sg::defaultCorrectiveGains());
    EXPECT_TRUE(p.virtual_slope.enabled);
}

TEST(FeedbackConfig, EveryMechanismAndTheGainMatrixByName) {
    const auto c = sc::Config::fromString(R"(
limit_cycle: {roll_magnitude_rad: 0.03, pitch_offset_rad: -0.01}
proportional: {enabled: false, deadband_sag_rad: 0.05, gain_lat: 0.5}
derivative: {wlbf_window_s: 0.2, gain_sag: 0.3}
integral: {half_life_s: 3.0, gain_sag: 0.8}
actions:
  gains:
    hip_angle_sag: {p_sag: 0.4, d_sag: 0.1}
    com_shift_lat: {i_lat: 0.02}
  disabled: [support_foot_angle_lat]
support_fade: {fade_phase_rad: 0.4}
timing: {enabled: false, gain_speed_up: 4.0}
virtual_slope: {min_angle_rad: 0.05}
)",
                                          "f.yaml");
    const auto p = wc::feedbackParams(c);
    c.finish();
    EXPECT_EQ(p.limit_cycle.roll_magnitude_rad, 0.03);
    EXPECT_EQ(p.limit_cycle.pitch_offset_rad, -0.01);
    EXPECT_FALSE(p.proportional.enabled);
    EXPECT_EQ(p.proportional.deadband_sag_rad, 0.05);
    EXPECT_EQ(p.proportional.gain_lat, 0.5);
    EXPECT_EQ(p.derivative.wlbf_window_s, 0.2);
    EXPECT_EQ(p.integral.half_life_s, 3.0);
    using A = sg::CorrectiveAction;
    using T = sg::FeedbackTerm;
    auto K = [&](A a, T t) {
        return p.actions.gains(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(t));
    };
    EXPECT_EQ(K(A::HipAngleSag, T::PSag), 0.4);
    EXPECT_EQ(K(A::HipAngleSag, T::DSag), 0.1);
    EXPECT_EQ(K(A::ComShiftLat, T::ILat), 0.02);
    EXPECT_EQ(K(A::ArmAngleSag, T::PSag), 0.0);  // the given matrix replaces the default
    EXPECT_FALSE(p.actions.action_enabled[static_cast<std::size_t>(A::SupportFootAngleLat)]);
    EXPECT_TRUE(p.actions.action_enabled[static_cast<std::size_t>(A::SupportFootAngleSag)]);
    EXPECT_EQ(p.support_fade.fade_phase_rad, 0.4);
    EXPECT_FALSE(p.timing.enabled);
    EXPECT_EQ(p.timing.gain_speed_up, 4.0);
    EXPECT_EQ(p.virtual_slope.min_angle_rad, 0.05);
}

TEST(FeedbackConfig, ErrorsNameTheKey) {
    EXPECT_NE(error("proportional: {gian_lat: 1}").find("proportional.gian_lat"),
              std::string::npos);
    EXPECT_NE(error("actions: {gains: {arm_angel_sag: {p_sag: 1}}}").find("arm_angel_sag"),
              std::string::npos);
    EXPECT_NE(error("actions: {gains: {arm_angle_sag: {p_sagg: 1}}}").find("p_sagg"),
              std::string::npos);
    EXPECT_NE(error("actions: {disabled: [wings]}").find("unknown corrective action 'wings'"),
              std::string::npos);
    EXPECT_NE(error("timing: {weight_factor: 0.5}").find("timing.weight_factor"),
              std::string::npos);
}

TEST(FeedbackConfig, TuningExcitation) {
    const auto c = sc::Config::fromString(R"(
excitation: {enabled: true, action: hip_angle_sag, start_after_s: 1.5, peak_amplitude: 0.1,
             base_frequency_hz: 0.05, min_frequency_hz: 0.3, max_frequency_hz: 6, count: 9}
)",
                                          "f.yaml");
    const auto p = wc::feedbackParams(c);
    c.finish();
    EXPECT_TRUE(p.excitation.enabled);
    EXPECT_EQ(p.excitation.action, sg::CorrectiveAction::HipAngleSag);
    EXPECT_EQ(p.excitation.start_after_s, 1.5);
    EXPECT_EQ(p.excitation.signal.peak_amplitude, 0.1);
    EXPECT_EQ(p.excitation.signal.count, 9);
    EXPECT_EQ(p.excitation.signal.max_frequency_hz, 6.0);
    EXPECT_FALSE(wc::feedbackParams(sc::Config::fromString("{}", "f.yaml")).excitation.enabled);
    EXPECT_NE(error("excitation: {action: tail_sag}").find("unknown corrective action 'tail_sag'"),
              std::string::npos);
    EXPECT_NE(error("excitation: {peak_amplitude: 3}").find("excitation.peak_amplitude"),
              std::string::npos);
}

TEST(FeedbackConfig, TheShippedConfigParses) {
    const auto all =
        sc::Config::loadFile(std::string(STRIDE_SOURCE_DIR) + "/config/processes.yaml");
    const auto f = all.section("walking_control").optionalSection("feedback");
    f.get<bool>("enabled", false);
    EXPECT_NO_THROW(wc::feedbackParams(f));
    EXPECT_NO_THROW(f.finish());
}

namespace {
// The described keys of P (dotted names) that `section` does not list.
template <class P>
std::vector<std::string> unlisted(const sc::Config& section) {
    std::vector<std::string> missing;
    for (const auto& row : sc::paramTable<P>()) {
        sc::Config c = section;
        std::string rest = row.name;
        for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
            const std::string head = rest.substr(0, dot);
            if (!c.has(head)) break;
            c = c.section(head);
            rest = rest.substr(dot + 1);
        }
        if (rest.find('.') != std::string::npos || !c.has(rest)) missing.push_back(row.name);
    }
    return missing;
}
}  // namespace

// processes.yaml's feedback section is the tuned record of every mechanism (the tests and the
// tuning tool build on it): each of its mechanisms lists every key its params struct declares
// (the excitation, off and used only by tools/tune, takes the declared defaults).
TEST(FeedbackConfig, TheShippedConfigListsEveryDeclaredKeyOfEachMechanism) {
    const auto all =
        sc::Config::loadFile(std::string(STRIDE_SOURCE_DIR) + "/config/processes.yaml");
    const auto f = all.section("walking_control").section("feedback");
    auto expectAll = [&](const char* name, const std::vector<std::string>& missing) {
        std::string list;
        for (const auto& m : missing) list += " " + m;
        EXPECT_TRUE(missing.empty()) << "walking_control.feedback." << name << " lacks" << list;
    };
    expectAll("limit_cycle", unlisted<sg::LimitCycleParams>(f.section("limit_cycle")));
    expectAll("proportional", unlisted<sg::ProportionalFeedbackParams>(f.section("proportional")));
    expectAll("derivative", unlisted<sg::DerivativeFeedbackParams>(f.section("derivative")));
    expectAll("integral", unlisted<sg::IntegralFeedbackParams>(f.section("integral")));
    expectAll("actions", unlisted<sg::CorrectiveActionParams>(f.section("actions")));
    expectAll("support_fade", unlisted<sg::SupportFootFadeParams>(f.section("support_fade")));
    expectAll("timing", unlisted<sg::TimingFeedbackParams>(f.section("timing")));
    expectAll("virtual_slope", unlisted<sg::VirtualSlopeParams>(f.section("virtual_slope")));
}
