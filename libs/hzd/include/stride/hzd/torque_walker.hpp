#pragma once
// One control tick of the steering paper's torque walking, from the estimated joint state to the
// joint torques: the stance leg and step start (StanceTracker), the state the torques will meet
// after the pipeline latency (LatencyPredictor), the law — the proposed ZMP / swing ankle /
// partial joint angles controller (eq. 10–31, ZmpController) or the classical computed torque
// (eq. 38, ComputedTorqueController) — then Γ of eq. (1) plus the drives' friction in the
// commanded direction (FrictionCompensation), and the errors against h^d(θ) the paper plots
// (Fig. 5, 9, 10). walking_control's `zmp` / `classical` controllers are this object behind LCM
// (processes/walking_control/hzd_control.hpp).

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/computed_torque.hpp"
#include "stride/hzd/friction_compensation.hpp"
#include "stride/hzd/gait_evaluator.hpp"
#include "stride/hzd/latency_predictor.hpp"
#include "stride/hzd/reference_gait.hpp"
#include "stride/hzd/stance_tracker.hpp"
#include "stride/hzd/zmp_controller.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::hzd {

enum class TorqueLaw { kZmp, kClassical };

enum class TorqueWalkerStatus {
    kOk = 0,
    kSingular,      ///< the ZMP law's A of eq. (30) is singular: no torques
    kInvalidInput,  ///< the law refused the state: no torques
};

struct TorqueWalkerParams {
    /// Horizon of the joint-PD reference (s): q + q̇ h + ½ q̈ h², q̇ + q̈ h of the commanded q̈.
    double prediction_s = 0.0;
    /// The drives' gearbox friction added to Γ: the laws' model has none, and on the 0.68 kg
    /// swing foot 0.3 N m of ankle friction against the PD of eq. (16) (400 1/s²) leaves ~0.25 rad
    /// of pitch error (measured: the foot lands on its heel); with the measured rate's sign alone
    /// the swing ankle roll and yaw stick at rest.
    FrictionCompensationParams friction;
    StanceTrackerParams stance;
    /// Both laws see the state predicted over the pipeline latency (off by default, on in
    /// config/overlays/adult_walk.yaml: with the friction's commanded direction it halves the q2
    /// error growth in Bullet, libs/hzd/README.md).
    LatencyPredictorParams latency;
    ZmpControllerParams zmp;
    ComputedTorqueParams classical;

    template <class V>
    void describe(V& v) {
        v.param("prediction_s", prediction_s, {0.0, 0.05}, "s",
                "horizon of the joint-PD reference under the commanded accelerations");
        v.section("friction", friction);
        v.section("stance", stance);
        v.section("latency", latency);
        v.section("zmp", zmp);
        v.section("classical", classical);
    }
};

class TorqueWalker {
  public:
    struct Input {
        Eigen::VectorXd q, qd;  ///< measured joint positions, velocities (model order)
        double t_s = 0.0;       ///< the sample's time (s), monotone
        common::Side estimator_stance = common::Side::kLeft;
        bool contact_left = false, contact_right = false;  ///< the estimator's contact flags
    };
    struct Output {
        TorqueWalkerStatus status = TorqueWalkerStatus::kInvalidInput;
        StanceTracker::Output stance;
        /// Γ plus the friction compensation (N m): the feed-forward torque to send.
        Eigen::VectorXd tau;
        Eigen::VectorXd qdd;  ///< the law's commanded accelerations
        /// kOk only: the joint-PD reference prediction_s ahead under qdd.
        Eigen::VectorXd position_ref_rad, velocity_ref_rad_s;
        Eigen::Vector2d zmp_m = Eigen::Vector2d::Zero();  ///< ZMP law: of (q, q̇, q̈), stance frame
        Eigen::Vector2d zmp_desired_m = Eigen::Vector2d::Zero();  ///< ZMP^d(θ)
        double rcond = 0.0;                                       ///< ZMP law: A's estimate
        // Against the reference at the present θ (Fig. 5, 9, 10).
        double theta_rate_rad_s = 0.0;
        double phase = 0.0;  ///< s of h^d at θ
        double theta_rate_error_rad_s = 0.0;
        double q2_error_rad = 0.0;
        double q2_rate_error_rad_s = 0.0;
        double max_torque_ratio = 0.0;  ///< max |tau| / the drive's limit
    };

    /// `drives` and `torque_limit_nm` in the model's joint order. Throws std::invalid_argument
    /// when the model is not a biped with left_ / right_ legs (BipedRoles).
    TorqueWalker(model::RobotModel model, ReferenceGait reference, const SoleGeometry& sole,
                 std::vector<DriveFriction> drives, Eigen::VectorXd torque_limit_nm, TorqueLaw law,
                 const TorqueWalkerParams& params);
    TorqueWalker(const TorqueWalker&) = delete;
    TorqueWalker& operator=(const TorqueWalker&) = delete;

    const Output& step(const Input& in);
    /// No torque is sent this tick (no estimate): the predictor's torque history has a gap.
    void reset() { predictor_.reset(); }
    const ReferenceGait& reference() const { return ref_; }

  private:
    model::RobotModel model_;
    BipedRoles roles_;
    ReferenceGait ref_;
    TorqueLaw law_;
    TorqueWalkerParams params_;
    Eigen::VectorXd torque_limit_;
    StanceTracker tracker_;
    LatencyPredictor predictor_;
    std::unique_ptr<ZmpController> zmp_;
    std::unique_ptr<ComputedTorqueController> classical_;
    FrictionCompensation friction_;
    StanceTracker::Input track_in_;
    ReferenceSample sample_;
    Output out_;
};

}  // namespace stride::hzd
