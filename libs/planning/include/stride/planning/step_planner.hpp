// DCM step planner of the step-timing paper: stage 1 at every step start, stage 2 QP and swing
// trajectory regeneration every control cycle, support switching and frame handling.
#pragma once

#include <Eigen/Core>

#include "stride/planning/lipm.hpp"
#include "stride/planning/nominal_step.hpp"
#include "stride/planning/step_adaptation.hpp"
#include "stride/planning/swing_trajectory.hpp"

namespace stride::planning {

/// Planar frame of the stance foot: origin at the foot (the CoP of the point-foot LIPM), x along
/// the walking heading. The QP and the step bounds live in this frame.
struct StanceFrame {
    Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
    double heading_rad = 0.0;
    Eigen::Vector2d toLocal(const Eigen::Vector2d& world) const;
    Eigen::Vector2d toWorld(const Eigen::Vector2d& local) const;
    Eigen::Vector2d vectorToWorld(const Eigen::Vector2d& local) const;
};

struct StepPlannerParams {
    LipmParams lipm;
    NominalStepParams nominal;  ///< Table I bounds, pelvis width
    StepAdaptationParams adaptation;
    SwingParams swing;
};

struct StepPlan {
    int step_index = 0;  ///< 0 for the first step after reset(), +1 at every support switch
    common::Side stance_foot = common::Side::kLeft;
    StanceFrame stance;
    double step_start_time_s = 0.0;  ///< time of the touchdown that started this step
    double time_in_step_s = 0.0;     ///< t
    double touchdown_time_s = 0.0;   ///< planned landing time of the swing foot (absolute)
    Eigen::Vector2d landing_world_m = Eigen::Vector2d::Zero();  ///< u_T in the world frame
    /// Heading of the next stance frame (the swing foot's yaw at landing), world frame.
    double landing_heading_rad = 0.0;
    NominalStep nominal;              ///< stage 1 of this step
    StepAdaptationResult adaptation;  ///< stage 2 of this cycle
    SwingState swing;  ///< desired swing-foot state at this cycle's time (world frame)
    SwingHeightStatus swing_status = SwingHeightStatus::kOptimal;
};

class DcmStepPlanner {
  public:
    explicit DcmStepPlanner(const StepPlannerParams& params = {});

    /// Start walking: `stance` foot is on the ground at stance_world_m since time_s, the other
    /// foot lifts off from swing_liftoff_world_m. Runs stage 1 with `velocity_m_s` and
    /// `yaw_rate_rad_s`.
    void reset(double time_s, common::Side stance, const Eigen::Vector2d& stance_world_m,
               const Eigen::Vector2d& swing_liftoff_world_m, double heading_rad,
               const Eigen::Vector2d& velocity_m_s, double yaw_rate_rad_s = 0.0);

    /// One control cycle: measured DCM (world frame), desired velocity (heading frame) and yaw
    /// rate (counter-clockwise). Both are used by stage 1 at the next step start (the paper's
    /// stage 1 runs once per step). Returns the plan for this cycle.
    const StepPlan& update(double time_s, const Eigen::Vector2d& dcm_world_m,
                           const Eigen::Vector2d& velocity_m_s, double yaw_rate_rad_s = 0.0);

    /// Touchdown of the swing foot at `landed_world_m`: it becomes the stance foot, the step index
    /// advances, stage 1 runs for the new step and the old stance foot starts its swing.
    void switchSupport(double time_s, const Eigen::Vector2d& landed_world_m);
    /// Convenience for time-based switching (as in the paper's LIPM): true when `time_s` reached
    /// the planned touchdown of the last update(), within kTouchdownTimeTolerance_s. Without the
    /// tolerance a touchdown planned exactly on the next tick (T = t + margin with margin = one
    /// period) could be missed by rounding and re-planned one margin later, forever.
    static constexpr double kTouchdownTimeTolerance_s = 1e-9;
    bool touchdownDue(double time_s) const {
        return time_s >= plan_.touchdown_time_s - kTouchdownTimeTolerance_s;
    }

    /// The heading of the next step's frame. By default each step's frame is the previous one
    /// turned by its nominal yaw change (ψ = ω_z T_nom); a measured heading (e.g. the robot's yaw
    /// at touchdown) set here before switchSupport() replaces it for the next step.
    void setHeading(double heading_rad) { next_heading_rad_ = heading_rad; }
    /// The yaw rate for the next step's stage 1 (as update() sets it), e.g. a steering law's
    /// turn for the step about to start, set before switchSupport().
    void setYawRate(double yaw_rate_rad_s) { yaw_rate_rad_s_ = yaw_rate_rad_s; }

    const StepPlan& plan() const { return plan_; }
    /// The swing trajectory of the last update() (world frame, step time): evaluate it ahead of
    /// the current cycle, e.g. for samples from now to touchdown.
    const SwingTrajectory& swingTrajectory() const { return swing_; }
    const StepPlannerParams& params() const { return params_; }
    double omega() const { return omega_; }

  private:
    void beginStep(double time_s, common::Side stance, const Eigen::Vector2d& stance_world_m,
                   const Eigen::Vector2d& liftoff_world_m);

    StepPlannerParams params_;
    double omega_;
    StepAdaptationQp qp_;
    SwingTrajectory swing_;
    StepPlan plan_;
    Eigen::Vector2d velocity_m_s_ = Eigen::Vector2d::Zero();
    double yaw_rate_rad_s_ = 0.0;
    double next_heading_rad_ = 0.0;
    bool first_cycle_of_step_ = true;
};

}  // namespace stride::planning
