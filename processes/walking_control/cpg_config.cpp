#include "cpg_config.hpp"

#include <algorithm>
#include <string>

#include "feedback_config.hpp"
#include "stride/common/params.hpp"

namespace stride::walking_control {

namespace {

double rd(const common::Config& c, const std::string& k, double v, double lo, double hi) {
    return c.getInRange(k, v, lo, hi);
}

gait::CpgParams cpgParams(const common::Config& c) {
    gait::CpgParams p;
    auto h = c.optionalSection("halt_pose");
    auto& hp = p.halt;
    hp.leg_extension = rd(h, "leg_extension", hp.leg_extension, -0.1, 0.5);
    hp.leg_angle_x_rad = rd(h, "leg_angle_x_rad", hp.leg_angle_x_rad, -0.3, 0.5);
    hp.leg_angle_y_rad = rd(h, "leg_angle_y_rad", hp.leg_angle_y_rad, -0.5, 0.5);
    hp.leg_angle_z_rad = rd(h, "leg_angle_z_rad", hp.leg_angle_z_rad, -0.5, 0.5);
    hp.foot_angle_x_rad = rd(h, "foot_angle_x_rad", hp.foot_angle_x_rad, -0.3, 0.3);
    hp.foot_angle_y_rad = rd(h, "foot_angle_y_rad", hp.foot_angle_y_rad, -0.3, 0.3);
    hp.arm_extension = rd(h, "arm_extension", hp.arm_extension, 0.0, 0.8);
    hp.arm_angle_x_rad = rd(h, "arm_angle_x_rad", hp.arm_angle_x_rad, -0.5, 1.0);
    hp.arm_angle_y_rad = rd(h, "arm_angle_y_rad", hp.arm_angle_y_rad, -1.0, 1.0);
    hp.leg_angle_x_bias_rad = rd(h, "leg_angle_x_bias_rad", hp.leg_angle_x_bias_rad, -0.2, 0.2);
    hp.foot_angle_x_bias_rad = rd(h, "foot_angle_x_bias_rad", hp.foot_angle_x_bias_rad, -0.2, 0.2);
    auto cc = c.optionalSection("compliance");
    const auto leg = cc.getVector("leg", 6, {p.compliance.leg.begin(), p.compliance.leg.end()});
    const auto arm = cc.getVector("arm", 3, {p.compliance.arm.begin(), p.compliance.arm.end()});
    for (int i = 0; i < 6; ++i) p.compliance.leg[i] = std::clamp(leg[i], 0.0, 1.0);
    for (int i = 0; i < 3; ++i) p.compliance.arm[i] = std::clamp(arm[i], 0.0, 1.0);

    p.frequency_steps_s = rd(c, "frequency_steps_s", p.frequency_steps_s, 0.2, 4.0);
    p.double_support_rad = rd(c, "double_support_rad", p.double_support_rad, 0.0, 2.0);
    p.step_height = rd(c, "step_height", p.step_height, 0.0, 0.3);
    p.step_height_grad_x = rd(c, "step_height_grad_x", p.step_height_grad_x, 0.0, 0.3);
    p.step_height_grad_y = rd(c, "step_height_grad_y", p.step_height_grad_y, 0.0, 0.3);
    p.foot_lift_trim_rad = rd(c, "foot_lift_trim_rad", p.foot_lift_trim_rad, -0.3, 0.3);
    p.hip_angle_extension_compensation =
        c.get<bool>("hip_angle_extension_compensation", p.hip_angle_extension_compensation);
    p.sag_swing_grad_fwd_rad = rd(c, "sag_swing_grad_fwd_rad", p.sag_swing_grad_fwd_rad, 0.0, 0.6);
    p.sag_swing_grad_bwd_rad = rd(c, "sag_swing_grad_bwd_rad", p.sag_swing_grad_bwd_rad, 0.0, 0.6);
    p.lat_swing_grad_rad = rd(c, "lat_swing_grad_rad", p.lat_swing_grad_rad, 0.0, 0.5);
    p.rot_swing_grad_rad = rd(c, "rot_swing_grad_rad", p.rot_swing_grad_rad, 0.0, 0.8);
    p.sag_swing_phase_offset_rad =
        rd(c, "sag_swing_phase_offset_rad", p.sag_swing_phase_offset_rad, -1.0, 1.0);
    p.hip_swing_rad = rd(c, "hip_swing_rad", p.hip_swing_rad, 0.0, 0.3);
    p.hip_swing_grad_y_rad = rd(c, "hip_swing_grad_y_rad", p.hip_swing_grad_y_rad, 0.0, 0.3);
    p.hip_swing_phase_offset_rad =
        rd(c, "hip_swing_phase_offset_rad", p.hip_swing_phase_offset_rad, -1.5, 1.5);
    p.arm_swing_grad_rad = rd(c, "arm_swing_grad_rad", p.arm_swing_grad_rad, 0.0, 1.0);
    p.lean_grad_fwd_rad = rd(c, "lean_grad_fwd_rad", p.lean_grad_fwd_rad, -0.3, 0.3);
    p.lean_grad_bwd_rad = rd(c, "lean_grad_bwd_rad", p.lean_grad_bwd_rad, -0.3, 0.3);
    p.lean_acc_grad_x_rad_s = rd(c, "lean_acc_grad_x_rad_s", p.lean_acc_grad_x_rad_s, -1.0, 1.0);
    p.lean_acc_grad_y_rad_s = rd(c, "lean_acc_grad_y_rad_s", p.lean_acc_grad_y_rad_s, -1.0, 1.0);
    p.lean_acc_time_constant_s =
        rd(c, "lean_acc_time_constant_s", p.lean_acc_time_constant_s, 0.0, 2.0);
    p.start_blend_phase_rad = rd(c, "start_blend_phase_rad", p.start_blend_phase_rad, 0.1, 20.0);
    p.stop_blend_phase_rad = rd(c, "stop_blend_phase_rad", p.stop_blend_phase_rad, 0.1, 20.0);
    p.stopping_gcv_norm = rd(c, "stopping_gcv_norm", p.stopping_gcv_norm, 0.0, 0.5);
    auto g = c.optionalSection("command");
    auto& gl = p.command;
    gl.max_norm = rd(g, "max_norm", gl.max_norm, 0.0, 2.0);
    gl.max_acc_x_per_s = rd(g, "max_acc_x_per_s", gl.max_acc_x_per_s, 1e-3, 10.0);
    gl.max_acc_y_per_s = rd(g, "max_acc_y_per_s", gl.max_acc_y_per_s, 1e-3, 10.0);
    gl.max_acc_z_per_s = rd(g, "max_acc_z_per_s", gl.max_acc_z_per_s, 1e-3, 10.0);
    gl.max_jerk_per_s2 = rd(g, "max_jerk_per_s2", gl.max_jerk_per_s2, 1e-3, 1e3);
    gl.decel_to_accel_ratio = rd(g, "decel_to_accel_ratio", gl.decel_to_accel_ratio, 0.1, 10.0);
    // eq. (10) soft saturation of the final abstract pose and the knee clamp
    // (gait/pose_limits.hpp).
    p.limits = common::readParams<gait::PoseLimitParams>(c.optionalSection("pose_limits"));
    return p;
}

planning::StepPlanFollowerParams stepPlanParams(const common::Config& c, const gait::CpgParams& cpg,
                                                const gait::MetricCommandMapParams& map) {
    planning::StepPlanFollowerParams p;
    p.timing_enabled = c.get<bool>("timing", p.timing_enabled);
    p.location_enabled = c.get<bool>("location", p.location_enabled);
    p.supersedes_timing_feedback =
        c.get<bool>("supersedes_timing_feedback", p.supersedes_timing_feedback);
    p.nominal_frequency_steps_s = cpg.frequency_steps_s;
    p.max_offset = rd(c, "max_step_offset", p.max_offset, 0.0, 2.0);
    p.max_offset_rate_per_s =
        rd(c, "max_step_offset_rate_per_s", p.max_offset_rate_per_s, 0.01, 100.0);
    p.max_plan_age_s = rd(c, "max_plan_age_s", p.max_plan_age_s, 0.001, 1.0);
    auto& k = p.coupling;
    k.min_frequency_steps_s = rd(c, "min_frequency_steps_s", k.min_frequency_steps_s, 0.1, 10.0);
    k.max_frequency_steps_s = rd(c, "max_frequency_steps_s", k.max_frequency_steps_s, 0.1, 10.0);
    // The step a unit gait command makes at the nominal rate (the calibrated command map).
    k.forward_step_per_unit_m = map.max_forward_m_s / cpg.frequency_steps_s;
    k.backward_step_per_unit_m = map.max_backward_m_s / cpg.frequency_steps_s;
    k.sideways_step_per_unit_m = map.max_sideways_m_s / cpg.frequency_steps_s;
    return p;
}

}  // namespace

CpgControlSettings cpgControlSettings(const common::Config& cfg, bool walk_enabled) {
    CpgControlSettings s;
    s.walk_enabled = walk_enabled;
    s.use_feedforward = cfg.get<bool>("use_feedforward", true);
    s.feedforward_torques = cfg.get<bool>("feedforward_torques", true);
    s.command_timeout_s = cfg.getInRange("command_timeout_s", 0.5, 0.01, 60.0);
    s.joint_command = common::readParams<gait::JointCommandParams>(cfg);
    s.cpg = cpgParams(cfg.optionalSection("cpg"));
    s.map = common::readParams<gait::MetricCommandMapParams>(cfg.optionalSection("command_map"));
    auto fbc = cfg.optionalSection("feedback");
    s.feedback_enabled = fbc.get<bool>("enabled", false);
    s.feedback = feedbackParams(fbc);
    const auto spc = cfg.optionalSection("step_plan");
    s.step_plan_enabled = spc.get<bool>("enabled", false);
    s.step_plan_turning = spc.get<bool>("turning", true);
    s.step_plan = stepPlanParams(spc, s.cpg, s.map);
    return s;
}

}  // namespace stride::walking_control
