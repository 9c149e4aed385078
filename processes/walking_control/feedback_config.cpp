#include "feedback_config.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "stride/common/params.hpp"

namespace stride::walking_control {

namespace {

// The corrective action called `n` (gait::name); anything else fails on `key`.
gait::CorrectiveAction actionNamed(const common::Config& c, const char* key, const std::string& n) {
    for (std::size_t a = 0; a < gait::kCorrectiveActions; ++a) {
        const auto action = static_cast<gait::CorrectiveAction>(a);
        if (gait::name(action) == n) return action;
    }
    c.fail(key, "unknown corrective action '" + n + "'");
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
    A = common::readParams(ac, A);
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
                    row.getInRange(tn, 0.0, -1e3, 1e3);
            }
        }
    }
    for (const auto& d : ac.get<std::vector<std::string>>("disabled", {}))
        A.action_enabled[static_cast<std::size_t>(actionNamed(ac, "disabled", d))] = false;

    p.support_fade = common::readParams(f.optionalSection("support_fade"), p.support_fade);
    p.timing = common::readParams(f.optionalSection("timing"), p.timing);  // eq. (15)-(17)
    p.virtual_slope = common::readParams(f.optionalSection("virtual_slope"), p.virtual_slope);

    const auto ec = f.optionalSection("excitation");  // §VI tuning (tools/tune)
    auto& E = p.excitation;
    E = common::readParams(ec, E);
    E.action =
        actionNamed(ec, "action", ec.get<std::string>("action", std::string(gait::name(E.action))));
    return p;
}

}  // namespace stride::walking_control
