#pragma once
// A drive's gearbox friction, eq. (2) of the fused-angle paper (§III-A):
//   friction(q̇) = α1 q̇ + sgn(q̇) (α2 (1 − β) + α3 β),  β = exp(−|q̇| / v_s)  (Stribeck blend)
// One home for the model: the simulator's servo model applies it (sim/servo_model.hpp) and the
// torque laws' feed-forward cancels it (hzd/friction_compensation.hpp), both from robot.yaml
// servo.groups (robot/robot_yaml.hpp reads the keys below).

namespace stride::actuation {

struct DriveFriction {
    double viscous_nm_s_rad = 0.0;  ///< α1
    double coulomb_nm = 0.0;        ///< α2
    double static_nm = 0.0;         ///< α3 (breakaway)
    double stribeck_rad_s = 0.1;    ///< v_s

    template <class V>
    void describe(V& v) {
        v.param("viscous_friction_nm_s_rad", viscous_nm_s_rad, {0.0, 100.0}, "N m s/rad",
                "alpha_1 of eq. (2): viscous gearbox friction (also when limp)");
        v.param("coulomb_friction_nm", coulomb_nm, {0.0, 100.0}, "N m", "alpha_2 of eq. (2)");
        v.param("static_friction_nm", static_nm, {0.0, 100.0}, "N m",
                "alpha_3 of eq. (2): breakaway friction at rest");
        v.param("stribeck_velocity_rad_s", stribeck_rad_s, {1e-6, 100.0}, "rad/s",
                "v_s of the Stribeck blend beta = exp(-|qdot| / v_s)");
    }
};

/// |friction(q̇)| of eq. (2): α1 |q̇| + α2 (1 − β) + α3 β (the full static friction at rest).
double frictionMagnitude(const DriveFriction& f, double velocity_rad_s);

/// friction(q̇) of eq. (2), signed with the motion (0 at rest).
double signedFriction(const DriveFriction& f, double velocity_rad_s);

}  // namespace stride::actuation
