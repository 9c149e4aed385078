// Feed-forward of the drives' gearbox friction (the servo model of eq. (2) of the fused-angle
// paper: viscous, Coulomb, static with a Stribeck velocity; robot.yaml servo.groups) for the torque
// laws of the steering paper, whose model (eq. 1) has no friction.
//
// The friction opposes the motion, so the compensation needs its direction. The measured rate
// alone gives none for a joint at rest, and a stuck joint stays stuck: in Bullet the adult robot's
// swing ankle roll and yaw joints sat at q̇ = 0 for most of the swing (the static friction, 0.15 and
// 0.1 N m, above the law's 0.01–0.16 N m on a 0.68 kg foot) and the swing sole reached 0.1 rad of
// roll error and 0.08 rad of pitch error against h^d (libs/hzd/README.md). The direction here is
// that of the rate the law asks for when the torque acts: q̇ + q̈ lookahead (the commanded q̈ of
// eq. 30–31 over the pipeline latency); a joint at rest gets the breakaway torque in the direction
// of its commanded acceleration. The magnitude is the servo model's at the measured rate
// (actuation::frictionMagnitude, the one home of eq. 2).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "stride/actuation/drive_friction.hpp"

namespace stride::hzd {

/// One drive's friction (robot.yaml servo.groups; the simulator's servo model applies the same).
using actuation::DriveFriction;

struct FrictionCompensationParams {
    bool enabled = true;
    /// The direction's sign is smoothed as tanh(q̇_dir / this) (rad/s): no chatter about rest.
    double sign_rate_rad_s = 0.02;
    /// q̇_dir = q̇ + q̈ lookahead (s): the pipeline latency from the sample to the torque acting
    /// (3 ticks of 1 ms in the adult group, latency_predictor.hpp). 0: the measured rate alone
    /// (a joint at rest gets no compensation and stays stuck).
    double lookahead_s = 0.003;

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "add robot.yaml's drive friction to the law's torques");
        v.param("sign_rate_rad_s", sign_rate_rad_s, {1e-4, 1.0}, "rad/s",
                "rate smoothing of the friction's sign (tanh)");
        v.param("lookahead_s", lookahead_s, {0.0, 0.05}, "s",
                "direction from qdot + qddot * this (the commanded motion when the torque acts)");
    }
};

class FrictionCompensation {
  public:
    struct Input {
        const Eigen::VectorXd* qd = nullptr;   ///< measured joint rates
        const Eigen::VectorXd* qdd = nullptr;  ///< the law's commanded accelerations
    };
    /// `drives` in joint order; disabled params: step() returns zeros.
    FrictionCompensation(std::vector<DriveFriction> drives, const FrictionCompensationParams& p);
    /// The torque to add to Γ, one entry per joint.
    const Eigen::VectorXd& step(const Input& in);

  private:
    std::vector<DriveFriction> drives_;
    FrictionCompensationParams params_;
    Eigen::VectorXd tau_;
};

}  // namespace stride::hzd
