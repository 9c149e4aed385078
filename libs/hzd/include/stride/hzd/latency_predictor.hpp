// Compensation of the control pipeline's latency (issue 15). In the full group the controller's
// torque acts on the robot L = 3 ticks after the joint sample it was computed from (lockstep:
// EST_STATE(t) carries the joints of t − 1 ms, walking_control at t + 1 ms sees it, servo_driver
// forwards JOINT_CMD at t + 2 ms, the sim applies it over [t + 3, t + 4) ms; measured on a log),
// while the proposed law (eq. 30–31) is an exact linearisation that assumes the torque acts on the
// state it was computed from. The predictor feeds the law the measured (q, q̇) integrated forward
// L ticks on the stance-rooted model (eq. 1) under the L torques already sent, which are exactly
// the torques acting in that interval (each held for one tick): the law is the same, its input is
// where the robot will be when its torque acts. On the rigid model a pure 3-tick delay makes the
// q2 error at the Poincaré section grow (−3.6e−5, −1.8e−2, +3.0e−2, −2.2e−2 rad, a fall in step 5)
// and the predictor restores the 10-step walk (test_latency_predictor.cpp).
//
// Across an impact the prediction would need the impact map at an unknown instant, and while a real
// foot lands (a corner, then the sole, over several ms in Bullet) the rigid stance-rooted model is
// wrong: for settle_s after a step start no torque is kept and the measured state is passed
// through, and the prediction resumes L ticks later. In Bullet (libs/hzd/README.md) it makes the
// first step's tracking 6x closer to the reference but does not make the robot walk: the growth
// there is Bullet's impact, not the delay. Off by default (`enabled`).
#pragma once

#include <Eigen/Core>

#include <deque>

#include "stride/common/side.hpp"
#include "stride/hzd/biped_roles.hpp"
#include "stride/hzd/rk4.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::hzd {

struct LatencyPredictorParams {
    bool enabled = false;
    /// Ticks from the sample to the tick in which its torque acts (the lockstep pipeline's
    /// latency, measured in the adult group: libs/hzd/README.md).
    int latency_ticks = 3;
    double tick_s = 0.001;  ///< the controller's (and the torque hold's) period
    int substeps = 1;       ///< RK4 steps per tick
    /// No prediction this long after a step start (s): the impact and the landing foot's settling
    /// (Bullet: the joint rates jump for ~10 ms) are no motion of the rigid stance-rooted model.
    double settle_s = 0.05;

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled,
               "feed the law the state predicted over the pipeline latency (else the measured)");
        v.param("latency_ticks", latency_ticks, {0, 20}, "ticks",
                "ticks from the state sample to the tick its torque acts in");
        v.param("tick_s", tick_s, {1e-4, 0.01}, "s", "controller tick = torque hold");
        v.param("substeps", substeps, {1, 20}, "", "RK4 steps per tick of the prediction");
        v.param("settle_s", settle_s, {0.0, 0.5}, "s",
                "no prediction this long after a step start (impact, landing)");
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
        /// Time since the step start (the impact; StanceTracker): before settle_s the landing
        /// foot does not obey the stance-rooted model and the measured state is passed through.
        double time_in_step_s = 1e9;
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
    bool settling_ = false;
    common::Side stance_ = common::Side::kLeft;
    Output out_;
    Rk4Stages stages_;
};

}  // namespace stride::hzd
