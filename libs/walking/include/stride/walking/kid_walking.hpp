// The kid robot's walking pipeline, one cycle per step() (walking_control's controllers cpg and
// halt): the walk command (m/s, rad/s) -> the dimensionless gait command (command map) -> the CPG
// of the fused-angle paper §III-C, with
//  - the fused angle feedback (§V, gait::FusedAngleFeedback) on the estimated fused angles when
//    feedback_enabled,
//  - the step plan follower (planning::StepPlanFollower) when step_plan_enabled: the planned
//    touchdown time sets the phase rate, the planned landing the step size, as the fused-angle
//    paper did with its capture steps; with step_plan_turning the gait also turns by the plan's
//    per-step yaw change (landing yaw over the nominal step duration replaces the commanded yaw
//    rate while the plan is followed), so the heading the planner plans is the heading walked;
// then the CPG's joint pose blended in from the power-on pose and differentiated
// (gait::JointCommandFilter) and the feed-forward torques of the single support models weighted
// by the CPG's support coefficients (§III-A, model::FeedForwardTorques).
// Times come in as the loop's microseconds, so that the periods and ages are the same doubles
// whichever process hosts the pipeline.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>

#include "stride/common/side.hpp"
#include "stride/gait/command_map.hpp"
#include "stride/gait/cpg.hpp"
#include "stride/gait/feedback_pipeline.hpp"
#include "stride/gait/joint_command.hpp"
#include "stride/model/feed_forward_torques.hpp"
#include "stride/model/leg_kinematics.hpp"
#include "stride/model/robot_model.hpp"
#include "stride/planning/step_plan_follower.hpp"

namespace stride::walking {

/// The kid robot's model and its legs' analytic kinematics (the CPG's inverse <-> joint
/// conversions and the feed-forward torques refer to them).
struct KidModels {
    model::RobotModel model;
    model::LegKinematics left;
    model::LegKinematics right;
    /// Throws common::ConfigError unless `model` has the kid's 18 joints (model::kidJointOrder).
    static KidModels fromModel(model::RobotModel model);
};

/// The pipeline's settings (walking_control's section: processes/walking_control/cpg_config.hpp
/// reads them, each library's params struct declaring its own keys).
struct KidWalkingParams {
    bool walk_enabled = true;         ///< false: controller `halt`, the CPG never walks
    bool use_feedforward = true;      ///< JOINT_CMD.use_feedforward: the servos' eq. (3) offsets
    bool feedforward_torques = true;  ///< false: zero feed-forward torques
    double command_timeout_s = 0.5;   ///< no walk command for this long: the gait stops
    gait::JointCommandParams joint_command;  ///< start-up blend, differentiation
    gait::CpgParams cpg;
    gait::MetricCommandMapParams map;
    bool feedback_enabled = false;
    gait::FusedAngleFeedbackParams feedback;
    bool step_plan_enabled = false;
    bool step_plan_turning = true;
    planning::StepPlanFollowerParams step_plan;

    /// walking_control's own keys and the two switches of its `feedback` and `step_plan`
    /// sections. The parameter sets above have describe()s of their own and are read beside
    /// this (walking_control's cpg_config: the feedback gain table by name, the follower's
    /// coupling derived from the command map).
    template <class V>
    void describe(V& v) {
        v.flag("use_feedforward", use_feedforward,
               "JOINT_CMD.use_feedforward: the servos' eq. (3) offsets");
        v.flag("feedforward_torques", feedforward_torques, "false: zero feed-forward torques");
        v.param("command_timeout_s", command_timeout_s, {0.01, 60.0}, "s",
                "no walk command for this long: the gait stops");
        FeedbackSwitch fb{feedback_enabled};
        v.section("feedback", fb);
        StepPlanSwitches sp{step_plan_enabled, step_plan_turning};
        v.section("step_plan", sp);
    }

  private:
    struct FeedbackSwitch {
        bool& enabled;
        template <class V>
        void describe(V& v) {
            v.flag("enabled", enabled, "the fused angle feedback (fused-angle paper §IV) on");
        }
    };
    struct StepPlanSwitches {
        bool& enabled;
        bool& turning;
        template <class V>
        void describe(V& v) {
            v.flag("enabled", enabled, "follow STEP_PLAN's step timing and landing");
            v.flag("turning", turning, "follow the plan's turn per step too");
        }
    };
};

/// The newest walk command (WALK_CMD).
struct WalkCommand {
    bool received = false;
    int64_t received_us = 0;  ///< when it arrived (the loop's clock)
    bool walk = false;
    double vx_m_s = 0.0, vy_m_s = 0.0, wz_rad_s = 0.0;
};

/// The newest fused angle estimate (EST_STATE).
struct FusedAngleEstimate {
    bool received = false;
    int64_t utime_us = 0;  ///< time of the estimate
    double fused_roll_rad = 0.0, fused_pitch_rad = 0.0;
};

/// The newest step plan (STEP_PLAN; all fields as last received, zero before any).
struct StepPlan {
    bool received = false;
    bool valid = false;
    int64_t utime_us = 0;
    common::Side support = common::Side::kLeft;
    double time_to_touchdown_s = 0.0;
    Eigen::Vector2d landing_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d nominal_landing_m = Eigen::Vector2d::Zero();
    double landing_yaw_rad = 0.0;  ///< the planned step's yaw change
    double nominal_step_duration_s = 0.0;
};

struct KidWalkingInput {
    int64_t now_us = 0;  ///< this cycle's time (the loop's clock)
    WalkCommand walk;
    FusedAngleEstimate estimate;
    StepPlan plan;
};

struct KidWalkingOutput {
    gait::JointCommandOutput joint;         ///< the joint command (robot.yaml joint order)
    Eigen::VectorXd feedforward_torque_nm;  ///< zero unless feedforward_torques
    gait::CpgOutput gait;
    gait::FusedAngleFeedbackOutput feedback;  ///< meaningful when feedback_enabled
    /// The follower's state (its defaults, not following, when step_plan_enabled is false).
    planning::StepPlanFollowerOutput step_plan;
};

class KidWalking {
  public:
    /// `period_s`: the loop period (the first cycle's time step, the feedback filters' lengths);
    /// `start_rad` and `start_compliance`: the power-on pose and compliances (robot.yaml halt
    /// pose), where the start-up blend starts. Throws std::invalid_argument on bad sizes or
    /// parameters.
    KidWalking(const KidWalkingParams& params, std::shared_ptr<const KidModels> models,
               double period_s, const Eigen::VectorXd& start_rad,
               const std::array<double, 18>& start_compliance);

    const KidWalkingOutput& step(const KidWalkingInput& in);
    const KidWalkingOutput& output() const { return out_; }
    const KidWalkingParams& params() const { return p_; }

  private:
    gait::CpgFeedbackInput feedbackInput(const KidWalkingInput& in, double dt_s);

    KidWalkingParams p_;
    std::shared_ptr<const KidModels> models_;  // ff_ and cpg_ refer to it
    model::FeedForwardTorques ff_;
    gait::Cpg cpg_;
    double period_s_;
    gait::FusedAngleFeedback feedback_;
    planning::StepPlanFollower step_follower_;
    gait::JointCommandFilter joint_command_;
    Eigen::VectorXd support_coeffs_;
    bool started_ = false;
    int64_t start_us_ = 0, prev_us_ = 0;
    KidWalkingOutput out_;
};

}  // namespace stride::walking
