// What the generated reference gait must do (stride-hzd-reference). One home for each number.
#pragma once

#include "stride/hzd/gait_evaluator.hpp"

namespace stride::hzd::tool {

struct GaitSpec {
    /// The robot's sole, from its robot.yaml (hzd::soleOf; the adult's: 0.207 x 0.08 m, centre
    /// 0.02 m ahead of the ankle, 0.05925 m below it).
    SoleGeometry sole;
    /// Swing sole lands this far ahead of the stance sole (x). 0.30 m: IPOPT found no feasible
    /// point from the guess on the adult robot (local infeasibility at the touchdown height).
    double step_length_m = 0.25;
    /// Lateral distance of the sole centres (m); the hip spacing keeps the legs vertical in roll.
    double step_width_m = 0.19;
    int degree = 6;                ///< Bézier degree M of each joint (paper's optimum not given)
    double duration_min_s = 0.40;  ///< bounds of the step duration T (s)
    double duration_max_s = 0.90;
    double duration_guess_s = 0.60;
    int samples = 25;           ///< collocation phases s_k = k/(K−1) for the path constraints
    double clearance_m = 0.04;  ///< lowest swing corner ≥ clearance·(4s(1−s))² above the ground
    double zmp_margin_m = 0.02;           ///< ZMP at least this far inside every sole edge
    double friction = 0.7;                ///< μ for the stance foot and the impact impulse
    double min_normal_force_ratio = 0.3;  ///< F_z ≥ this × m g
    double min_theta_rate_rad_s = 0.05;   ///< θ̇ ≥ this (strictly monotone θ, eq. 8)
    double min_feet_gap_m = 0.12;  ///< lateral distance of the sole centres ≥ this (no collision)
    double max_torso_tilt_rad = 0.15;
    // The touchdown as Bullet's rigid box contact can reproduce it (eq. 7 is an instantaneous
    // impact; a sole arriving fast or rotating makes a several-ms, bouncing corner-first impact in
    // the simulator: libs/hzd/README.md, "Why the Bullet walk diverges"). Negative: no bound.
    double touchdown_max_sink_m_s = -1.0;
    /// The swing sole centre's downward speed at s = 1 ≥ this (m/s; ≤ 0: none): a sole arriving
    /// too slowly makes the touchdown time hang on millimetres of height error.
    double touchdown_min_sink_m_s = 0.0;  ///< swing sole centre's downward speed at s = 1 ≤ this
    /// |roll|, |pitch| rate of the swing foot at s = 1 ≤ this (rad/s)
    double touchdown_max_rotation_rad_s = -1.0;
    /// |yaw| rate of the swing foot at s = 1 ≤ this (rad/s): Bullet's friction has to stop it
    double touchdown_max_yaw_rate_rad_s = -1.0;
    double touchdown_max_slip_m_s = -1.0;  ///< |x|, |y| speed of the swing sole centre at s = 1
    double hip_height_m = 0.74;            ///< initial guess: hip above the stance ankle
    // Objective: ∫ΓᵀΓ dt / L (energy of the paper's "minimization of the energy consumption",
    // as the usual torque-squared proxy), scaled to O(1), plus the torso tilt.
    double torque_weight = 1e-4;
    double torso_weight = 10.0;
    int max_iterations = 600;
};

}  // namespace stride::hzd::tool
