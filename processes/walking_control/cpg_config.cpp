#include "cpg_config.hpp"

#include "feedback_config.hpp"
#include "stride/common/params.hpp"

namespace stride::walking_control {

namespace {

planning::StepPlanFollowerParams stepPlanParams(const common::Config& c, const gait::CpgParams& cpg,
                                                const gait::MetricCommandMapParams& map) {
    // Keys and ranges: StepPlanFollowerParams::describe(); the nominal rate is the CPG's.
    auto p = common::readParams<planning::StepPlanFollowerParams>(c);
    p.nominal_frequency_steps_s = cpg.frequency_steps_s;
    auto& k = p.coupling;
    // The step a unit gait command makes at the nominal rate (the calibrated command map).
    k.forward_step_per_unit_m = map.max_forward_m_s / cpg.frequency_steps_s;
    k.backward_step_per_unit_m = map.max_backward_m_s / cpg.frequency_steps_s;
    k.sideways_step_per_unit_m = map.max_sideways_m_s / cpg.frequency_steps_s;
    return p;
}

}  // namespace

walking::KidWalkingParams cpgControlSettings(const common::Config& cfg, bool walk_enabled) {
    // Keys, defaults and ranges: KidWalkingParams::describe() and the sets' own describe()s.
    auto s = common::readParams<walking::KidWalkingParams>(cfg);
    s.walk_enabled = walk_enabled;
    s.joint_command = common::readParams<gait::JointCommandParams>(cfg);
    s.cpg = common::readParams<gait::CpgParams>(cfg.optionalSection("cpg"));
    s.map = common::readParams<gait::MetricCommandMapParams>(cfg.optionalSection("command_map"));
    const auto fbc = cfg.optionalSection("feedback");
    s.feedback = feedbackParams(fbc);
    const auto spc = cfg.optionalSection("step_plan");
    s.step_plan = stepPlanParams(spc, s.cpg, s.map);
    return s;
}

}  // namespace stride::walking_control
