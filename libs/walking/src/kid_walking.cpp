#include "stride/walking/kid_walking.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "stride/model/kid_robot.hpp"

namespace stride::walking {

KidModels KidModels::fromModel(model::RobotModel model) {
    if (model.jointNames() != model::kidJointOrder())
        throw std::invalid_argument("KidModels: expected the kid robot's 18 joints in order, got " +
                                    std::to_string(model.numDofs()) + " joints");
    model::LegKinematicsParams lp;
    lp.foot_link = "left_foot";
    auto left =
        model::LegKinematics::fromModel(model, model::LegJointNames::withPrefix("left_"), lp);
    lp.foot_link = "right_foot";
    auto right =
        model::LegKinematics::fromModel(model, model::LegJointNames::withPrefix("right_"), lp);
    return KidModels{std::move(model), std::move(left), std::move(right)};
}

KidWalking::KidWalking(const KidWalkingParams& params, std::shared_ptr<const KidModels> models,
                       double period_s, const Eigen::VectorXd& start_rad,
                       const std::array<double, 18>& start_compliance)
    : p_(params),
      models_(std::move(models)),
      ff_(models_->model),
      cpg_(p_.cpg, models_->left, models_->right),
      period_s_(period_s),
      feedback_(p_.feedback, period_s_),
      step_follower_(p_.step_plan),
      joint_command_(p_.joint_command, start_rad, start_compliance),
      support_coeffs_(2) {
    out_.joint = joint_command_.output();
    out_.feedforward_torque_nm = Eigen::VectorXd::Zero(start_rad.size());
    out_.gait = cpg_.output();
}

// Everything the feedback mechanisms add to the CPG this cycle (zero when both are off).
gait::CpgFeedbackInput KidWalking::feedbackInput(const KidWalkingInput& in, double dt_s) {
    gait::CpgFeedbackInput fb;
    const auto& gait = cpg_.output();  // the previous cycle's phase, command and lean
    if (p_.feedback_enabled && in.estimate.received) {
        gait::FusedAngleFeedbackInput f;
        f.t_s = in.estimate.utime_us * 1e-6;
        f.dt_s = dt_s;
        f.fused_roll_rad = in.estimate.fused_roll_rad;
        f.fused_pitch_rad = in.estimate.fused_pitch_rad;
        f.gait_phase_rad = gait.phase_rad;
        f.gcv_x = gait.gcv.x;
        f.nominal_frequency_steps_s = p_.cpg.frequency_steps_s;
        f.walking = gait.walking;
        f.steady_walking = gait.state == gait::CpgState::Walking;
        f.gait_lean_pitch_rad = gait.lean_pitch_rad;
        const auto& o = feedback_.update(f);
        fb.offsets = o.pose_offsets;
        fb.support_fade_left = o.support_fade_left;
        fb.support_fade_right = o.support_fade_right;
        fb.frequency_delta_steps_s = o.timing.frequency_delta_steps_s;
        fb.virtual_slope = o.virtual_slope;
    }
    if (p_.step_plan_enabled) {
        planning::StepPlanInput plan;
        plan.step.valid = in.plan.received && in.plan.valid;
        plan.step.stance = in.plan.support;
        plan.step.time_to_touchdown_s = in.plan.time_to_touchdown_s;
        plan.step.plan_age_s = (in.now_us - in.plan.utime_us) * 1e-6;
        plan.step.landing_m = in.plan.landing_m;
        plan.nominal_landing_m = in.plan.nominal_landing_m;
        const auto& so = step_follower_.update(dt_s, plan, gait.phase_rad,
                                               gait.state == gait::CpgState::Walking);
        // The plan's timing replaces or adds to the timing feedback's (StepPlanFollowerParams).
        fb.frequency_delta_steps_s = step_follower_.phaseRateDelta(fb.frequency_delta_steps_s);
        fb.step_gcv_offset.x = so.step_offset.x();
        fb.step_gcv_offset.y = so.step_offset.y();
    }
    return fb;
}

const KidWalkingOutput& KidWalking::step(const KidWalkingInput& in) {
    const int64_t now_us = in.now_us;
    // The first cycle steps by the loop period; later ones by the time that passed.
    const double dt_s = started_ ? std::max(1e-6, (now_us - prev_us_) * 1e-6) : period_s_;
    if (!started_) start_us_ = now_us;
    started_ = true;
    prev_us_ = now_us;
    const double since_start_s = (now_us - start_us_) * 1e-6;
    // A stale command (none for command_timeout_s) stops the gait; so does the start-up blend
    // not being done (the legs are still on their way from the power-on pose).
    const bool fresh =
        in.walk.received && (now_us - in.walk.received_us) * 1e-6 <= p_.command_timeout_s;
    const bool walk = p_.walk_enabled && fresh && in.walk.walk &&
                      since_start_s >= p_.joint_command.startup_blend_s;
    // The planned turn while the plan is followed (the last cycle's follower state: the plan's
    // yaw is per step, a cycle's lag does not matter).
    const bool plan_turns = p_.step_plan_enabled && p_.step_plan_turning && in.plan.received &&
                            in.plan.valid && step_follower_.output().following &&
                            in.plan.nominal_step_duration_s > 1e-3;
    const double wz_rad_s =
        plan_turns ? in.plan.landing_yaw_rad / in.plan.nominal_step_duration_s : in.walk.wz_rad_s;
    const auto target = gait::toGaitCommand(in.walk.vx_m_s, in.walk.vy_m_s, wz_rad_s, p_.map);

    const auto fb = feedbackInput(in, dt_s);
    const auto& gait = cpg_.update(walk, target, dt_s, fb);
    // The power-on pose (robot.yaml) -> the gait's pose, differentiated.
    gait::JointCommandInput joint_in;
    joint_in.since_start_s = since_start_s;
    joint_in.dt_s = dt_s;
    joint_in.pose = gait.joint;
    joint_in.compliance = p_.cpg.compliance.toArray();
    const auto& jc = joint_command_.step(joint_in);
    // §III-A: the single support models' torques, weighted by the support coefficients.
    support_coeffs_ << gait.support_coeff_left, gait.support_coeff_right;
    if (p_.feedforward_torques)
        ff_.compute(jc.position_rad, jc.velocity_rad_s, jc.acceleration_rad_s2, support_coeffs_,
                    out_.feedforward_torque_nm);
    else
        out_.feedforward_torque_nm.setZero();
    out_.joint = jc;
    out_.gait = gait;
    out_.feedback = feedback_.output();
    out_.step_plan = step_follower_.output();
    return out_;
}

}  // namespace stride::walking
