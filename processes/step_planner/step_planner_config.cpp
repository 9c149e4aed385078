#include "step_planner_config.hpp"

#include <string>

#include "stride/common/params.hpp"

namespace stride::processes {

StepPlannerSettings stepPlannerSettings(const common::Config& c) {
    auto p = common::readParams<StepPlannerSettings>(c);
    auto& gp = p.planner;
    const auto sw = c.get<std::string>("support_switching", "gait");
    if (sw != "gait" && sw != "timer")
        c.fail("support_switching", "must be gait or timer, got '" + sw + "'");
    gp.switch_on_gait_phase = sw == "gait";
    if (gp.steering_enabled && !gp.heading_from_estimator)
        c.optionalSection("steering")
            .fail("enabled",
                  "steering needs heading_from_estimator: true (q0 is the measured yaw)");

    auto& nom = gp.planner.nominal;
    const auto& lim = nom.limits;
    const auto n = c.optionalSection("nominal");
    if (lim.step_length_min_m >= lim.step_length_max_m)
        n.fail("step_length_max_m", "must exceed step_length_min_m");
    if (lim.step_width_min_m >= lim.step_width_max_m)
        n.fail("step_width_max_m", "must exceed step_width_min_m");
    if (lim.step_duration_min_s >= lim.step_duration_max_s)
        n.fail("step_duration_max_s", "must exceed step_duration_min_s");
    if (nom.pelvis_width_m < lim.step_width_min_m || nom.pelvis_width_m > lim.step_width_max_m)
        n.fail("pelvis_width_m", "must lie in [step_width_min_m, step_width_max_m]");
    const auto ltb = n.get<std::string>("lateral_timing_bound", "foot_separation");
    if (ltb == "foot_separation")
        nom.lateral_timing_bound = planning::LateralTimingBound::kFootSeparation;
    else if (ltb == "paper_eq7")
        nom.lateral_timing_bound = planning::LateralTimingBound::kPaperEq7;
    else
        n.fail("lateral_timing_bound", "must be foot_separation or paper_eq7, got '" + ltb + "'");
    const auto& s = gp.planner.swing;
    if (s.apex_height_m > s.max_height_m)
        c.optionalSection("swing").fail("apex_height_m", "must not exceed max_height_m");
    return p;
}

}  // namespace stride::processes
