#include "stride/planning/step_planner.hpp"

#include <cmath>

namespace stride::planning {

Eigen::Vector2d StanceFrame::toLocal(const Eigen::Vector2d& world) const {
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    const Eigen::Vector2d d = world - origin_m;
    return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

Eigen::Vector2d StanceFrame::vectorToWorld(const Eigen::Vector2d& local) const {
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    return Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

Eigen::Vector2d StanceFrame::toWorld(const Eigen::Vector2d& local) const {
    return origin_m + vectorToWorld(local);
}

DcmStepPlanner::DcmStepPlanner(const StepPlannerParams& params)
    : params_(params),
      omega_(params.lipm.omega()),
      qp_(params.adaptation, params.nominal.limits, omega_),
      swing_(params.swing) {}

void DcmStepPlanner::reset(double time_s, common::Side stance,
                           const Eigen::Vector2d& stance_world_m,
                           const Eigen::Vector2d& swing_liftoff_world_m, double heading_rad,
                           const Eigen::Vector2d& velocity_m_s, double yaw_rate_rad_s) {
    velocity_m_s_ = velocity_m_s;
    yaw_rate_rad_s_ = yaw_rate_rad_s;
    next_heading_rad_ = heading_rad;
    qp_.resetWarmStart();
    plan_ = StepPlan{};
    plan_.step_index = -1;  // beginStep increments
    beginStep(time_s, stance, stance_world_m, swing_liftoff_world_m);
}

void DcmStepPlanner::beginStep(double time_s, common::Side stance,
                               const Eigen::Vector2d& stance_world_m,
                               const Eigen::Vector2d& liftoff_world_m) {
    plan_.step_index += 1;
    plan_.stance_foot = stance;
    plan_.stance.origin_m = stance_world_m;
    plan_.stance.heading_rad = next_heading_rad_;
    plan_.step_start_time_s = time_s;
    plan_.time_in_step_s = 0.0;
    // Stage 1, once per step (eq. 6–10).
    plan_.nominal =
        computeNominalStep(params_.nominal, omega_, velocity_m_s_, stance, yaw_rate_rad_s_);
    // The step frame turns by ψ per step: the next step's frame, unless setHeading() says else.
    plan_.landing_heading_rad = plan_.stance.heading_rad + plan_.nominal.yaw_change_rad;
    next_heading_rad_ = plan_.landing_heading_rad;
    plan_.touchdown_time_s = time_s + plan_.nominal.duration_s;
    plan_.landing_world_m = plan_.stance.toWorld(plan_.nominal.landing_m);
    plan_.adaptation = StepAdaptationResult{};
    first_cycle_of_step_ = true;
    swing_.start(Eigen::Vector3d(liftoff_world_m.x(), liftoff_world_m.y(), 0.0));
    plan_.swing = swing_.state();
}

const StepPlan& DcmStepPlanner::update(double time_s, const Eigen::Vector2d& dcm_world_m,
                                       const Eigen::Vector2d& velocity_m_s, double yaw_rate_rad_s) {
    velocity_m_s_ = velocity_m_s;
    yaw_rate_rad_s_ = yaw_rate_rad_s;
    const double t = time_s - plan_.step_start_time_s;
    plan_.time_in_step_s = t;
    StepAdaptationInput in;
    in.time_in_step_s = t;
    in.dcm_local_m = plan_.stance.toLocal(dcm_world_m);
    in.stance = plan_.stance_foot;
    in.nominal = plan_.nominal;
    in.previous_step_duration_s = first_cycle_of_step_ ? -1.0 : plan_.adaptation.step_duration_s;
    plan_.adaptation = qp_.solve(in);
    first_cycle_of_step_ = false;
    plan_.touchdown_time_s = plan_.step_start_time_s + plan_.adaptation.step_duration_s;
    plan_.landing_world_m = plan_.stance.toWorld(plan_.adaptation.landing_local_m);
    if (params_.swing.enabled) {
        plan_.swing = swing_.update(t, plan_.landing_world_m, plan_.adaptation.step_duration_s);
        plan_.swing_status = swing_.heightStatus();
    }
    return plan_;
}

void DcmStepPlanner::switchSupport(double time_s, const Eigen::Vector2d& landed_world_m) {
    const Eigen::Vector2d old_stance = plan_.stance.origin_m;
    beginStep(time_s, common::opposite(plan_.stance_foot), landed_world_m, old_stance);
}

}  // namespace stride::planning
