// The rigid flat-foot hybrid model of the steering paper (§2.2, §5): single support phases with the
// stance foot as a fixed root, integrated under any torque controller, and the impact map (eq. 7)
// when the swing sole meets the ground. It is the model the controller and the reference are built
// on (the paper's own stability analysis runs on it); the Bullet simulation is the test of the
// real robot. Used to check that the reference is a periodic orbit of the closed loop and to
// measure the per-step errors at the Poincaré section θ = 0.4 θ_i + 0.6 θ_f (§5.1).
//
// Flat-foot contact is an assumption of this model: each tick reports the ZMP margin and F_z so a
// caller can tell when the real foot would rotate or lift (then the model is no longer valid).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/gait_evaluator.hpp"
#include "stride/hzd/impact_map.hpp"
#include "stride/hzd/reference_gait.hpp"
#include "stride/hzd/zmp_model.hpp"

namespace stride::hzd {

struct HybridWalkerParams {
    double control_period_s = 0.001;  ///< torque held constant over a tick (zero-order hold)
    int substeps = 1;                 ///< RK4 steps per tick (one 1 ms step: smooth single support)
    double max_step_duration_s = 2.0;  ///< a step with no impact by then ends the run (fallen)
};

/// One single-support tick as seen by a controller.
struct HybridState {
    Eigen::VectorXd q, qd;
    Stance stance = Stance::kLeft;
    bool step_started = false;
    double time_in_step_s = 0.0;
};

/// Per step: the state at the Poincaré section, mirrored to left-stance coordinates.
struct HybridStepRecord {
    Stance stance = Stance::kLeft;
    double duration_s = 0.0;
    bool reached_section = false;
    Eigen::VectorXd q_section, qd_section;  ///< left-stance coordinates (E applied for right)
    double theta_rate_section = 0.0;
    double min_zmp_margin_m = 1e9;  ///< smallest ZMP margin to the sole edges over the step
    double min_normal_force_n = 1e9;
};

class HybridWalker {
  public:
    using Controller = std::function<bool(const HybridState&, Eigen::VectorXd& tau)>;

    HybridWalker(const model::RobotModel& model, const BipedRoles& roles,
                 const ReferenceGait& reference, const SoleGeometry& sole,
                 const HybridWalkerParams& params);
    /// Runs `steps` steps from (q, q̇) in single support on `stance`. Stops early when the
    /// controller fails or a step does not end (returns the records so far).
    std::vector<HybridStepRecord> run(Eigen::VectorXd q, Eigen::VectorXd qd, Stance stance,
                                      int steps, const Controller& controller) const;

  private:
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

}  // namespace stride::hzd
