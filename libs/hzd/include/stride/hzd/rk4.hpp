#pragma once
// One classical Runge–Kutta (RK4) step of the second-order system q̈ = a(q, q̇), the integrator of
// both the hybrid walker (the controller re-evaluated per stage) and the latency predictor (a
// torque held over the tick): one copy of the stage arithmetic.

#include <Eigen/Core>

namespace stride::hzd {

/// The stage accelerations' storage (kept by the caller: no allocation per step for them).
struct Rk4Stages {
    Eigen::VectorXd k1, k2, k3, k4;
};

/// One step of length h from (q0, v0) into (q1, v1), which may alias q0 / v0. `accel(stage, q, qd,
/// dt, qdd)` gives q̈ at stage 0..3, evaluated at dt = 0, h/2, h/2, h after the step start; it
/// returns false to abort the step (then false is returned and q1, v1 are unchanged).
template <class Accel>
bool rk4Step(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double h, Accel&& accel,
             Rk4Stages& k, Eigen::VectorXd& q1, Eigen::VectorXd& v1) {
    if (!accel(0, q0, v0, 0.0, k.k1)) return false;
    const Eigen::VectorXd qa = q0 + 0.5 * h * v0, va = v0 + 0.5 * h * k.k1;
    if (!accel(1, qa, va, 0.5 * h, k.k2)) return false;
    const Eigen::VectorXd qb = q0 + 0.5 * h * va, vb = v0 + 0.5 * h * k.k2;
    if (!accel(2, qb, vb, 0.5 * h, k.k3)) return false;
    const Eigen::VectorXd qc = q0 + h * vb, vc = v0 + h * k.k3;
    if (!accel(3, qc, vc, h, k.k4)) return false;
    q1 = q0 + h / 6.0 * (v0 + 2.0 * va + 2.0 * vb + vc);
    v1 = v0 + h / 6.0 * (k.k1 + 2.0 * k.k2 + 2.0 * k.k3 + k.k4);
    return true;
}

}  // namespace stride::hzd
