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
