#pragma once
// step_planner's configuration (config/processes.yaml step_planner): the numbers as declared in
// StepPlannerSettings::describe() (defaults: the kid robot's, GaitStepPlannerParams), the
// enumerations and the bounds' consistency checked by stepPlannerSettings().

#include "stride/common/config.hpp"
#include "stride/planning/gait_step_planner.hpp"

namespace stride::processes {

struct StepPlannerSettings {
    planning::GaitStepPlannerParams planner;
    double command_timeout_s = 0.5;  // no WALK_CMD for this long: plan invalid
    double input_timeout_s = 0.1;    // older EST_STATE / GAIT_STATE count as missing

    template <class V>
    void describe(V& v) {
        v.param("command_timeout_s", command_timeout_s, {0.01, 10.0}, "s",
                "no WALK_CMD for this long: plan invalid (as walking_control)");
        v.param("input_timeout_s", input_timeout_s, {0.005, 10.0}, "s",
                "EST_STATE / GAIT_STATE older than this count as missing");
        planner.describe(v);
    }
};

/// Reads the `step_planner` section; throws common::ConfigError naming the key.
StepPlannerSettings stepPlannerSettings(const common::Config& section);

}  // namespace stride::processes
