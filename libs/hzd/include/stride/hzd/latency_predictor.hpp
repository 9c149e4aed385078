// Compensation of the control pipeline's latency (issue 15). In the full group the controller's
// torque acts on the robot L ticks after the sample it was computed from (lockstep: SERVO_STATE ->
// JOINT_STATE -> EST_STATE -> JOINT_CMD -> SERVO_CMD -> sim), while the proposed law (eq. 30–31)
// is an exact linearisation that assumes the torque acts on the state it was computed from. On the
// rigid model a pure delay of L ticks makes the q2 error at the Poincaré section grow step by step
// as in Bullet (tests/unit/hzd/test_latency_predictor.cpp), so the law is fed the state predicted
// over the latency instead: the measured (q, q̇) integrated forward L ticks on the stance-rooted
// model (eq. 1) under the L torques already sent, which are exactly the torques that act in that
// interval (each held for one tick). A state predictor, not a change of the law: the law is the
// same, its input is where the robot will be when its torque acts.
//
// Across an impact the prediction would need the impact map at an unknown instant: for L ticks
// after a stance change the measured state is passed through unchanged (the step-start polynomials
// u_c, ξ_xyc are re-fitted during the impact anyway, StanceTrackerParams::impact_duration_s).
#pragma once

#include <Eigen/Core>

#include <deque>

#include "stride/common/side.hpp"
#include "stride/hzd/biped_roles.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::hzd {

struct LatencyPredictorParams {
    bool enabled = false;
    /// Ticks from the sample to the tick in which its torque acts (the lockstep pipeline's
    /// latency, measured in the adult group: libs/hzd/README.md).
    int latency_ticks = 3;
    double tick_s = 0.001;  ///< the controller's (and the torque hold's) period
    int substeps = 1;       ///< RK4 steps per tick

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled,
               "feed the law the state predicted over the pipeline latency (else the measured)");
        v.param("latency_ticks", latency_ticks, {0, 20}, "ticks",
                "ticks from the state sample to the tick its torque acts in");
        v.param("tick_s", tick_s, {1e-4, 0.01}, "s", "controller tick = torque hold");
        v.param("substeps", substeps, {1, 20}, "", "RK4 steps per tick of the prediction");
    }
};

/// q̈ of the stance-rooted model under the joint torques Γ: M(q) q̈ + b(q, q̇) = Γ (eq. 1, the
/// stance foot fixed, gravity −z in its frame).
void stanceDynamics(const model::RobotModel& model, int stance_link, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, const Eigen::VectorXd& tau, Eigen::VectorXd& qdd);

class LatencyPredictor {
  public:
    struct Input {
        Eigen::VectorXd q, qd;  ///< the measured state (model order), latency_ticks old
        common::Side stance = common::Side::kLeft;
    };
    struct Output {
        Eigen::VectorXd q, qd;   ///< the state when this tick's torque acts
        bool predicted = false;  ///< false: the measured state passed through
    };

    /// Keeps a reference to model and roles.
    LatencyPredictor(const model::RobotModel& model, const BipedRoles& roles,
                     const LatencyPredictorParams& params);
    const Output& step(const Input& in);
    /// The torque this tick sends (after step()): it acts in the prediction of the next ticks.
    void sent(const Eigen::VectorXd& tau);
    void reset();
    const LatencyPredictorParams& params() const { return params_; }

  private:
    const model::RobotModel& model_;
    const BipedRoles& roles_;
    LatencyPredictorParams params_;
    std::deque<Eigen::VectorXd> sent_;  // the last latency_ticks torques, oldest first
    bool have_stance_ = false;
    common::Side stance_ = common::Side::kLeft;
    Output out_;
    Eigen::VectorXd k1v_, k2v_, k3v_, k4v_, qa_, va_;
};

}  // namespace stride::hzd
