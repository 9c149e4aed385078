// Shared fixture for the libs/hzd tests: the 14-DOF test biped of data/hzd_fixture.urdf.
#pragma once

#include <Eigen/Core>

#include <random>
#include <string>

#include "stride/hzd/biped_roles.hpp"
#include "stride/model/robot_model.hpp"

namespace stride::hzd::test {

inline const model::RobotModel& fixtureModel() {
    static const model::RobotModel m = model::RobotModel::fromUrdfFile(
        std::string(STRIDE_SOURCE_DIR) + "/tests/unit/hzd/data/hzd_fixture.urdf");
    return m;
}

inline const BipedRoles& fixtureRoles() {
    static const BipedRoles r(fixtureModel(), LegNames::withPrefix("left_"),
                              LegNames::withPrefix("right_"));
    return r;
}

inline constexpr double kFixtureSoleHeight_m = 0.05925;

inline Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = u(rng);
    return v;
}

}  // namespace stride::hzd::test

#include "stride/hzd/reference_gait.hpp"

namespace stride::hzd::test {

/// A smooth, non-periodic one-step trajectory with θ increasing (not a walking gait): for the tests
/// of the controller pieces, which must hold along any reference.
inline ReferenceGait syntheticReference(int degree = 5) {
    const auto& m = fixtureModel();
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kLeft);
    std::mt19937 rng(42);
    Eigen::MatrixXd alpha(14, degree + 1);
    for (int k = 0; k <= degree; ++k) alpha.col(k) = randomVector(rng, 14, 0.05);
    for (int k = 0; k <= degree; ++k) {
        // θ from about −0.2 to 0.2 (θ = ±q_ankle_pitch + ... with the URDF sign).
        alpha(r.stance_ankle_pitch, k) =
            r.theta_coeff[r.stance_ankle_pitch] * (-0.2 + 0.4 * k / degree);
        alpha(r.stance_knee, k) = 0.4;
        alpha(r.stance_ankle_pitch, k) -= r.theta_coeff[r.stance_ankle_pitch] * 0.2;  // knee/2
    }
    Eigen::VectorXd th(3);
    th << -1.0, 0.0, 1.0;
    Eigen::MatrixXd zmp(2, 3);
    zmp << 0.02, 0.03, 0.04, 0.0, 0.005, 0.0;
    return ReferenceGait(alpha, 0.6, r.theta_coeff, th, zmp, m.jointNames());
}

}  // namespace stride::hzd::test
