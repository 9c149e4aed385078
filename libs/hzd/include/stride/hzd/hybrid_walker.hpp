// The rigid flat-foot hybrid model of the steering paper (§2.2, §5): single support phases with the
// stance foot as a fixed root, integrated under any torque controller, and the impact map (eq. 7)
// when the swing sole meets the ground. It is the model the controller and the reference are built
// on (the paper's own stability analysis runs on it); the Bullet simulation is the test of the
// real robot. Used to check that the reference is a periodic orbit of the closed loop, to measure
// the per-step errors at the Poincaré section θ = 0.4 θ_i + 0.6 θ_f (§5.1) and, by PoincareMap, to
// evaluate the restricted Poincaré map P^z itself.
//
// Events are located exactly: the section crossing θ = θ* and the touchdown (the swing sole's
// centre reaching the ground plane) are found by root finding on the integrated state inside the
// RK4 sub-step where they happen (regula falsi on the sub-step length, the held torque unchanged),
// so the map from one section to the next is a smooth function of the start state, as its
// finite-difference Jacobian needs. The next step's control ticks start at the impact instant.
//
// Flat-foot contact is an assumption of this model: each tick reports the ZMP margin and F_z so a
// caller can tell when the real foot would rotate or lift (then the model is no longer valid).
//
// The world pose of the stance foot is carried across steps (flat ground: the new stance foot's
// pose at touchdown projected to the ground plane, yaw kept), for the walking direction of §7.1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <vector>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/gait_evaluator.hpp"
#include "stride/hzd/impact_map.hpp"
#include "stride/hzd/reference_gait.hpp"
#include "stride/hzd/zmp_model.hpp"

namespace stride::hzd {

struct HybridWalkerParams {
    double control_period_s = 0.001;   ///< controller tick (torque held over it unless per-stage)
    int substeps = 1;                  ///< RK4 steps per tick
    double max_step_duration_s = 2.0;  ///< a step with no impact by then ends the run (fallen)
    /// False: zero-order hold, the controller runs once per tick (a digital torque loop). True:
    /// the controller is evaluated at every RK4 stage, i.e. the continuous-time closed loop of
    /// eq. (30)–(31) whose zero dynamics §5 analyses; the integration error is then RK4's alone.
    bool control_per_stage = false;
    /// Root finding stops when the event time is known to this (s).
    double event_tolerance_s = 1e-12;

    template <class V>
    void describe(V& v) {
        v.param("control_period_s", control_period_s, {1e-5, 0.01}, "s",
                "controller tick of the rigid-model closed loop");
        v.param("substeps", substeps, {1, 100}, "", "RK4 steps per tick");
        v.param("max_step_duration_s", max_step_duration_s, {0.1, 10.0}, "s",
                "a step without touchdown by then ends the run as fallen");
        v.flag("control_per_stage", control_per_stage,
               "evaluate the controller at every RK4 stage (continuous-time law) instead of "
               "holding the torque over the tick");
        v.param("event_tolerance_s", event_tolerance_s, {1e-15, 1e-6}, "s",
                "time accuracy of the section and touchdown events");
    }
};

/// One single-support evaluation as seen by a controller.
struct HybridState {
    Eigen::VectorXd q, qd;
    common::Side stance = common::Side::kLeft;
    bool step_started = false;  ///< first evaluation of a step just after its impact
    double time_in_step_s = 0.0;
};

/// Per step: the state at the Poincaré section (mirrored to left-stance coordinates), the
/// touchdown and the feet in the world.
struct HybridStepRecord {
    common::Side stance = common::Side::kLeft;
    double duration_s = 0.0;  ///< step start (impact or run start) to touchdown
    bool reached_section = false;
    bool landed = false;
    bool controller_failed = false;         ///< the controller returned no torque (the run ended)
    Eigen::VectorXd q_section, qd_section;  ///< left-stance coordinates (E applied for right)
    double theta_rate_section = 0.0;
    double time_section_s = 0.0;  ///< from the step start
    /// World poses at the section: stance foot (flat on the ground) and swing foot.
    Eigen::Isometry3d stance_foot_world = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d swing_foot_world_section = Eigen::Isometry3d::Identity();
    /// Pre-impact state (model coordinates) and the new stance foot's world pose.
    Eigen::VectorXd q_minus, qd_minus;
    Eigen::Isometry3d touchdown_foot_world = Eigen::Isometry3d::Identity();
    double min_zmp_margin_m = 1e9;  ///< smallest ZMP margin to the sole edges over the step
    double min_normal_force_n = 1e9;
};

struct HybridRunOptions {
    int steps = 1;  ///< impacts to go through (the run also ends at a fall)
    /// The start state lies inside a single support phase (e.g. on the Poincaré section): the
    /// first evaluation is not flagged step_started, and a start on the section records it.
    bool start_mid_step = false;
    /// End at the Poincaré section of the step after the last impact (a section-to-section map).
    bool stop_at_final_section = false;
    Eigen::Isometry3d stance_foot_world = Eigen::Isometry3d::Identity();
    /// Called when a step reaches the section (after the record's section fields are filled):
    /// an event-based controller sets its per-step terms here (§7.2).
    std::function<void(const HybridStepRecord&)> on_section;
};

class HybridWalker {
  public:
    using Controller = std::function<bool(const HybridState&, Eigen::VectorXd& tau)>;

    HybridWalker(const model::RobotModel& model, const BipedRoles& roles,
                 const ReferenceGait& reference, const SoleGeometry& sole,
                 const HybridWalkerParams& params);
    /// Runs `steps` steps from (q, q̇) just after an impact, in single support on `stance`. Stops
    /// early when the controller fails or a step does not end (returns the records so far).
    std::vector<HybridStepRecord> run(Eigen::VectorXd q, Eigen::VectorXd qd, common::Side stance,
                                      int steps, const Controller& controller) const;
    std::vector<HybridStepRecord> run(Eigen::VectorXd q, Eigen::VectorXd qd, common::Side stance,
                                      const HybridRunOptions& options,
                                      const Controller& controller) const;

    double thetaSection() const { return ref_.thetaSection(); }
    /// Height of the swing sole's centre above the stance sole plane: the touchdown surface.
    double swingSoleHeight(const StanceRoles& r, const Eigen::VectorXd& q) const;
    const HybridWalkerParams& params() const { return params_; }

  private:
    struct Integrator;
    void dynamics(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                  const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) const;
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    const ReferenceGait& ref_;
    SoleGeometry sole_;
    HybridWalkerParams params_;
    ZmpModel zmp_;
    ImpactMap impact_;
};

/// Yaw of a pose's x axis about the world z axis (rad): the foot direction angle of §7.1.
double yawOf(const Eigen::Isometry3d& pose);

}  // namespace stride::hzd
