// Which leg is the stance leg of the steering paper's controller, and when a step starts (§2.2:
// the single support phase ends when the swing foot touches the ground, the impact of eq. 7, and
// the legs exchange their roles). The controller's reference and outputs are per stance leg, so
// the switch must come at the impact: the estimator's support foot (the lower sole, with a
// hysteresis so that double support does not chatter) only changes once the old stance foot has
// lifted by that hysteresis, tens of ms after the impact. Here the switch is the touchdown seen by
// the kinematics (the swing sole's lowest corner reaches the stance sole's plane past mid-step),
// with the estimator's switch as the fallback (a touchdown the kinematics missed).
#pragma once

#include <Eigen/Core>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/gait_evaluator.hpp"
#include "stride/hzd/reference_gait.hpp"

namespace stride::hzd {

struct StanceTrackerParams {
    /// The swing sole's lowest corner at or below this height above the stance sole's plane (in
    /// the stance foot frame, the foot taken flat), with θ past mid-step: touchdown. Negative: the
    /// swing foot pressed in, i.e. the impact under way rather than the first corner's contact.
    /// Measured in Bullet (adult_walk, libs/hzd/README.md): +1 mm and −1 mm switch at the first
    /// corner's contact, during the impact's rate jumps, and the robot falls in step 2; −3 mm
    /// (with impact_duration_s 10 ms) walks 4 steps.
    double touchdown_height_m = -0.003;
    /// No new step within this time of the last one (s): the impact's rebound is no new step.
    double min_step_duration_s = 0.15;
    /// A real impact is no instant (eq. 7's model): the foot lands on a corner, then flat, over
    /// a few ms in which the joint rates jump. step_started stays true for this long after the
    /// touchdown, so the step-start polynomials u_c, ξ_xyc (eq. 27) are re-fitted to the state
    /// until the impact is over, instead of to the first corner's contact (s). 0: one tick.
    double impact_duration_s = 0.01;

    template <class V>
    void describe(V& v) {
        v.param("impact_duration_s", impact_duration_s, {0.0, 0.1}, "s",
                "step_started for this long after a touchdown (u_c re-fitted through the impact)");
        v.param("touchdown_height_m", touchdown_height_m, {-0.01, 0.02}, "m",
                "swing sole corner this close to the stance sole plane past mid-step: impact");
        v.param("min_step_duration_s", min_step_duration_s, {0.0, 2.0}, "s",
                "no new step sooner than this after the last one");
    }
};

enum class StanceSwitch {
    kNone = 0,
    kStart,      ///< first tick: both feet down -> the front foot (walking forward), else estimator
    kTouchdown,  ///< the kinematic touchdown
    kEstimator,  ///< the estimator changed its support foot to the swing foot
};

class StanceTracker {
  public:
    struct Input {
        Eigen::VectorXd q;  ///< joint positions, model order
        double t_s = 0.0;   ///< time (s), monotone
        common::Side estimator_stance = common::Side::kLeft;
        bool contact_left = false, contact_right = false;  ///< the estimator's contact flags
    };
    struct Output {
        common::Side stance = common::Side::kLeft;
        bool step_started = false;  ///< this tick begins a single support phase
        StanceSwitch cause = StanceSwitch::kNone;
        double time_in_step_s = 0.0;
        int steps = 0;  ///< touchdowns since the start
        double theta = 0.0;
        Eigen::Vector4d swing_corner_heights_m = Eigen::Vector4d::Zero();  ///< stance frame
    };

    /// Keeps references to model, roles and reference.
    StanceTracker(const model::RobotModel& model, const BipedRoles& roles,
                  const ReferenceGait& reference, const SoleGeometry& sole,
                  const StanceTrackerParams& params);
    /// Throws std::invalid_argument when q has the wrong size (a caller's bug: sizes are checked
    /// where the message is decoded).
    const Output& step(const Input& in);
    void reset() { started_ = false; }

  private:
    void begin(common::Side s, double t_s, StanceSwitch cause);
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    const ReferenceGait& ref_;
    SoleGeometry sole_;
    StanceTrackerParams params_;
    bool started_ = false;
    double step_start_s_ = 0.0;
    common::Side last_estimator_ = common::Side::kLeft;
    Output out_;
};

}  // namespace stride::hzd
