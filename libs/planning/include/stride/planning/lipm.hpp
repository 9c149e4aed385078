// Linear inverted pendulum and divergent component of motion, eq. (1)–(5) of the step-timing paper.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace stride::planning {

struct LipmParams {
    double com_height_m = 0.8;   ///< z0 (paper §IV-A: 80 cm)
    double gravity_m_s2 = 9.81;  ///< g
    /// ω0 = sqrt(g / z0), eq. (1).
    double omega() const { return std::sqrt(gravity_m_s2 / com_height_m); }

    template <class V>
    void describe(V& v) {
        v.param("com_height_m", com_height_m, {0.1, 2.0}, "m", "z0, the constant CoM height");
        v.param("gravity_m_s2", gravity_m_s2, {1.0, 20.0}, "m/s^2", "g");
    }
};

/// Horizontal CoM position and velocity (the CoM height is the constant z0).
struct LipmState {
    Eigen::Vector2d com_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d com_velocity_m_s = Eigen::Vector2d::Zero();
};

/// ξ = x + ẋ / ω0 (eq. 2).
inline Eigen::Vector2d dcm(const LipmState& s, double omega) {
    return s.com_m + s.com_velocity_m_s / omega;
}

/// ξ(t) = (ξ0 − u0) e^{ω0 t} + u0, eq. (3).
inline Eigen::Vector2d dcmAfter(const Eigen::Vector2d& dcm0, const Eigen::Vector2d& cop,
                                double omega, double t_s) {
    return (dcm0 - cop) * std::exp(omega * t_s) + cop;
}

/// Exact solution of ẍ = ω0² (x − u0) + a_ext over dt with constant CoP u0 and constant external
/// acceleration a_ext (a push F/m): the push is a CoP shift by −a_ext/ω0².
LipmState integrateLipm(
    const LipmState& s, const Eigen::Vector2d& cop, double omega, double dt_s,
    const Eigen::Vector2d& external_acceleration_m_s2 = Eigen::Vector2d::Zero());

}  // namespace stride::planning
