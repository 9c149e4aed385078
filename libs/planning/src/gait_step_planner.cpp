#include "stride/planning/gait_step_planner.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include "stride/math/rotations.hpp"
#include "stride/planning/gait_coupling.hpp"

namespace stride::planning {

void validate(const GaitStepPlannerParams& p) {
    if (p.swing_samples < 0) throw std::invalid_argument("swing_samples must be >= 0");
    if (p.steering_lag_steps < 0 || p.steering_lag_steps > p.kMaxSteeringLagSteps)
        throw std::invalid_argument("steering.lag_steps must be in [0, " +
                                    std::to_string(p.kMaxSteeringLagSteps) + "]");
    if (p.steering_enabled && !p.heading_from_estimator)
        throw std::invalid_argument("steering needs heading_from_estimator (q0 is measured)");
}

const char* toString(GaitStepPlannerStatus s) {
    switch (s) {
        case GaitStepPlannerStatus::kStanding:
            return "standing";
        case GaitStepPlannerStatus::kNoEstimate:
            return "no estimate";
        case GaitStepPlannerStatus::kWalkingOnTimer:
            return "walking on the timer";
        case GaitStepPlannerStatus::kWalking:
            return "walking";
        case GaitStepPlannerStatus::kSteering:
            return "steering";
        case GaitStepPlannerStatus::kDestinationReached:
            return "destination reached";
    }
    return "?";
}

GaitStepPlanner::GaitStepPlanner(const GaitStepPlannerParams& params)
    : params_(params),
      planner_(params.planner),
      limit_cycle_(params.limit_cycle),
      step_model_(params.step_model),
      deadband_(params.deadband) {
    validate(params_);
    // Capacity once, so that the per-cycle resizes do not allocate.
    out_.swing_time_s.reserve(static_cast<std::size_t>(params_.swing_samples));
    out_.swing_pos_m.reserve(static_cast<std::size_t>(params_.swing_samples));
}

// The steering law once per step, at its start (the Poincaré section of §7): q0 at the touchdown
// (eq. 39), the position the midpoint of the last two supports.
void GaitStepPlanner::steerStep(const GaitStepPlannerInput& in, double heading_rad,
                                double step_duration_s) {
    // Predicted q0: the measured one plus the turns planned but not yet walked.
    double pending_rad = 0.0;
    for (int j = 0; j < params_.steering_lag_steps; ++j) pending_rad += recent_turns_rad_[j];
    // A destination once reached stays reached until another target comes: walking on past it,
    // eq. (54) would turn the robot round to it again (and again), circling it.
    const bool stays_reached = in.target.mode == SteeringMode::kDestination &&
                               reached_destination_ &&
                               in.target.destination_m == reached_destination_m_;
    steering_ = steer_on_ && !stays_reached ? steer(params_.steering, in.target,
                                                    {odometry_.output().feet_midpoint_m,
                                                     math::wrapAngle(heading_rad + pending_rad)})
                                            : SteeringOutput{};
    if (steer_on_ && stays_reached) steering_.reached = true;
    if (in.target.mode != SteeringMode::kDestination) reached_destination_ = false;
    if (steering_.reached) {
        reached_destination_ = true;
        reached_destination_m_ = in.target.destination_m;
    }
    for (int j = GaitStepPlannerParams::kMaxSteeringLagSteps - 1; j > 0; --j)
        recent_turns_rad_[j] = recent_turns_rad_[j - 1];
    recent_turns_rad_[0] = steering_.turn_rad;
    steer_yaw_rate_rad_s_ = steer_on_ ? steering_.turn_rad / step_duration_s : 0.0;
    out_.steered_step = steer_on_;
}

double GaitStepPlanner::yawRate(const GaitStepPlannerInput& in) const {
    return steer_on_ ? steer_yaw_rate_rad_s_ : in.yaw_rate_rad_s;
}

const GaitStepPlannerOutput& GaitStepPlanner::step(const GaitStepPlannerInput& in) {
    out_.steered_step = false;
    if (in.have_estimate && in.new_estimate)
        odometry_.step({in.yaw_rad, in.estimate_support, in.com_m, in.support_foot_yaw_rad});
    if (!in.walking || !in.have_estimate) {
        active_ = false;
        have_last_residual_ = false;
        step_model_.endStep(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
        out_.valid = false;
        out_.status =
            in.walking ? GaitStepPlannerStatus::kNoEstimate : GaitStepPlannerStatus::kStanding;
        out_.measured_dcm_m = out_.planned_dcm_m = in.dcm_m;
        out_.swing_time_s.clear();
        out_.swing_pos_m.clear();
        return out_;
    }
    const double t = in.time_s;
    const common::Side phase_support =
        in.gait_walking ? supportFootFromPhase(in.gait_phase_rad) : in.estimate_support;
    const double heading_now = math::wrapAngle(in.yaw_rad);
    const double q0 = params_.q0_from_feet ? odometry_.output().walking_direction_rad : heading_now;
    out_.walking_direction_rad = q0;
    steer_on_ = params_.steering_enabled && in.target.mode != SteeringMode::kNone;
    if (!active_) {
        std::fill(std::begin(recent_turns_rad_), std::end(recent_turns_rad_), 0.0);
        // Stance foot at the origin, the swing foot beside it at the pelvis width.
        const double lp = params_.planner.nominal.pelvis_width_m;
        const Eigen::Vector2d swing(0.0, phase_support == common::Side::kLeft ? -lp : lp);
        steerStep(in, q0,
                  computeNominalStep(params_.planner.nominal, planner_.omega(), in.velocity_m_s,
                                     phase_support)
                      .duration_s);
        planner_.reset(t, phase_support, Eigen::Vector2d::Zero(), swing,
                       params_.heading_from_estimator ? q0 : 0.0, in.velocity_m_s, yawRate(in));
        active_ = true;
    } else if (params_.switch_on_gait_phase && in.gait_walking
                   ? phase_support != planner_.plan().stance_foot
                   : planner_.touchdownDue(t)) {
        if (params_.heading_from_estimator) planner_.setHeading(q0);
        steerStep(in, q0, planner_.plan().nominal.duration_s);
        planner_.setYawRate(yawRate(in));
        // The step ends: its last deviation is d(T) of the step model's fit.
        if (have_last_residual_) step_model_.endStep(last_residual_m_);
        planner_.switchSupport(t, planner_.plan().landing_world_m);
    }
    out_.status = params_.switch_on_gait_phase && !in.gait_walking
                      ? GaitStepPlannerStatus::kWalkingOnTimer
                  : !steer_on_        ? GaitStepPlannerStatus::kWalking
                  : steering_.reached ? GaitStepPlannerStatus::kDestinationReached
                                      : GaitStepPlannerStatus::kSteering;

    const StepPlan& before = planner_.plan();
    const Eigen::Vector2d ref = in.estimate_support == before.stance_foot
                                    ? before.stance.origin_m
                                    : Eigen::Vector2d(before.swing.position_m.head<2>());
    // The estimate's DCM is in the trunk's yaw frame: turned by the measured yaw, or (the
    // straight-walking default) by the planned heading.
    StanceFrame est_frame = before.stance;
    if (params_.heading_from_estimator) est_frame.heading_rad = heading_now;
    const Eigen::Vector2d dcm_world = ref + est_frame.vectorToWorld(in.dcm_m);
    // Deviation from the LIPM's nominal DCM at this time of the step, stance frame.
    const double t_in_step = t - before.step_start_time_s;
    const double phase01 = t_in_step / before.nominal.duration_s;
    const Eigen::Vector2d deviation =
        before.stance.toLocal(dcm_world) - nominalDcm(before.nominal, planner_.omega(), t_in_step);
    const Eigen::Vector2d expected = limit_cycle_.expected(before.stance_foot, phase01);
    limit_cycle_.learn(before.stance_foot, phase01, deviation);
    // The rest is a disturbance: scaled from the LIPM's gain to the touchdown to the gait's.
    const Eigen::Vector2d residual = deviation - expected;
    step_model_.record(phase01, residual);
    last_residual_m_ = residual;
    have_last_residual_ = true;
    const double lipm_gain =
        std::exp(planner_.omega() * std::max(0.0, before.nominal.duration_s - t_in_step));
    const Eigen::Vector2d ratio = step_model_.ratio(phase01, lipm_gain);
    // Of the residual, the part beyond the deadband is answered (all of it when disabled: the
    // last term is then exactly zero).
    const Eigen::Vector2d answered = deadband_.apply(residual);
    const Eigen::Vector2d removed =
        expected + step_model_.absorbed(residual, ratio) + ratio.cwiseProduct(residual - answered);
    const Eigen::Vector2d planned_world = dcm_world - before.stance.vectorToWorld(removed);
    const StepPlan& p = planner_.update(t, planned_world, in.velocity_m_s, yawRate(in));

    out_.valid = true;
    out_.plan = p;
    out_.measured_dcm_m = p.stance.toLocal(dcm_world);
    out_.planned_dcm_m = out_.measured_dcm_m - removed;
    sampleSwing();
    return out_;
}

// Swing samples from now to touchdown (stance frame), from this cycle's polynomials.
void GaitStepPlanner::sampleSwing() {
    const StepPlan& p = out_.plan;
    const auto& sw = planner_.swingTrajectory();
    const int ns = params_.planner.swing.enabled ? params_.swing_samples : 0;
    out_.swing_time_s.resize(static_cast<std::size_t>(ns));
    out_.swing_pos_m.resize(static_cast<std::size_t>(ns));
    for (int k = 0; k < ns; ++k) {
        const double dt = ns > 1 ? p.adaptation.time_to_touchdown_s * k / (ns - 1) : 0.0;
        const double ts = p.time_in_step_s + dt;
        const Eigen::Vector2d xy =
            p.stance.toLocal({sw.segmentX().position(ts), sw.segmentY().position(ts)});
        out_.swing_time_s[static_cast<std::size_t>(k)] = dt;
        out_.swing_pos_m[static_cast<std::size_t>(k)] = {xy.x(), xy.y(),
                                                         sw.vertical().position(ts)};
    }
}

}  // namespace stride::planning
