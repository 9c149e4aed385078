#include "feedback_config.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "stride/common/params.hpp"

namespace stride::walking_control {

namespace {

double rd(const common::Config& c, const std::string& k, double v, double lo, double hi) {
    return c.getInRange(k, v, lo, hi);
}

}  // namespace

gait::FusedAngleFeedbackParams feedbackParams(const common::Config& f) {
    gait::FusedAngleFeedbackParams p;

    // The mechanisms' numbers as declared (each params struct's describe()).
    p.limit_cycle = common::readParams(f.optionalSection("limit_cycle"), p.limit_cycle);  // §V-A
    p.proportional = common::readParams(f.optionalSection("proportional"), p.proportional);
    p.derivative = common::readParams(f.optionalSection("derivative"), p.derivative);
    p.integral = common::readParams(f.optionalSection("integral"), p.integral);

    const auto ac = f.optionalSection("actions");  // eq. (9)
    auto& A = p.actions;
    A.enabled = ac.get<bool>("enabled", A.enabled);
    if (ac.has("gains")) {
        const auto gc = ac.section("gains");
        A.gains.setZero();
        for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
            const std::string an(gait::name(static_cast<gait::CorrectiveAction>(a)));
            if (!gc.has(an)) continue;
            const auto row = gc.section(an);
            for (std::size_t t = 0; t < gait::kFeedbackTerms; ++t) {
                const std::string tn(gait::name(static_cast<gait::FeedbackTerm>(t)));
                A.gains(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(t)) =
                    rd(row, tn, 0.0, -1e3, 1e3);
            }
        }
    }
    for (const auto& d : ac.get<std::vector<std::string>>("disabled", {})) {
        bool found = false;
        for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
            if (gait::name(static_cast<gait::CorrectiveAction>(a)) == d) {
                A.action_enabled[a] = false;
                found = true;
            }
        }
        if (!found) ac.fail("disabled", "unknown corrective action '" + d + "'");
    }

    p.support_fade = common::readParams(f.optionalSection("support_fade"), p.support_fade);
    p.timing = common::readParams(f.optionalSection("timing"), p.timing);  // eq. (15)-(17)
    p.virtual_slope = common::readParams(f.optionalSection("virtual_slope"), p.virtual_slope);

    const auto ec = f.optionalSection("excitation");  // §VI tuning (tools/tune)
    auto& E = p.excitation;
    E.enabled = ec.get<bool>("enabled", E.enabled);
    const auto action = ec.get<std::string>("action", std::string(gait::name(E.action)));
    bool known = false;
    for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
        if (gait::name(static_cast<gait::CorrectiveAction>(a)) == action) {
            E.action = static_cast<gait::CorrectiveAction>(a);
            known = true;
        }
    }
    if (!known) ec.fail("action", "unknown corrective action '" + action + "'");
    E.start_after_s = rd(ec, "start_after_s", E.start_after_s, 0.0, 600.0);
    auto& S = E.signal;
    S.frequencies_hz = ec.get<std::vector<double>>("frequencies_hz", S.frequencies_hz);
    S.base_frequency_hz = rd(ec, "base_frequency_hz", S.base_frequency_hz, 1e-3, 100.0);
    S.min_frequency_hz = rd(ec, "min_frequency_hz", S.min_frequency_hz, 1e-3, 100.0);
    S.max_frequency_hz = rd(ec, "max_frequency_hz", S.max_frequency_hz, 1e-3, 100.0);
    S.count = static_cast<int>(rd(ec, "count", S.count, 1, 200));
    S.peak_amplitude = rd(ec, "peak_amplitude", S.peak_amplitude, 0.0, 1.0);
    S.offset = rd(ec, "offset", S.offset, -1.0, 1.0);
    S.ramp_in_s = rd(ec, "ramp_in_s", S.ramp_in_s, 0.0, 60.0);
    return p;
}

}  // namespace stride::walking_control
