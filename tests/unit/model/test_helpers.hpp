// Shared helpers for the model tests.
#pragma once

#include "stride/model/robot_model.hpp"

#include <Eigen/Core>

#include <random>
#include <string>

namespace stride::model::testing {

inline std::string dataPath(const std::string& file) {
    return std::string(STRIDE_SOURCE_DIR) + "/tests/unit/model/data/" + file;
}

inline Eigen::VectorXd randomVector(std::mt19937& rng, int n, double amplitude) {
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = u(rng);
    return v;
}

// Random joint angles inside the URDF limits (or +-amplitude where unlimited), kept a margin away.
inline Eigen::VectorXd randomConfiguration(std::mt19937& rng, const RobotModel& m,
                                           double amplitude = 1.0) {
    Eigen::VectorXd q(m.numDofs());
    for (int i = 0; i < m.numDofs(); ++i) {
        double lo = std::max(m.dofJoint(i).lower_rad, -amplitude);
        double hi = std::min(m.dofJoint(i).upper_rad, amplitude);
        const double margin = 0.05 * (hi - lo);
        std::uniform_real_distribution<double> u(lo + margin, hi - margin);
        q[i] = u(rng);
    }
    return q;
}

// Angular velocity vector from a rotation derivative: [w]x = dR R^T.
inline Eigen::Vector3d vee(const Eigen::Matrix3d& W) {
    return Eigen::Vector3d(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                           0.5 * (W(1, 0) - W(0, 1)));
}

}  // namespace stride::model::testing
