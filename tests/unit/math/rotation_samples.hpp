#pragma once
// Shared by the rotation and fused-angle tests: random rotations and a comparison up to q ~ -q.

#include <Eigen/Geometry>

#include <algorithm>
#include <random>

namespace stride::testing {

/// Largest coefficient difference between two quaternions, up to the sign ambiguity q ~ -q.
inline double quatDiff(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return std::min((a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(),
                    (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff());
}

/// Uniform over the rotations (a normalised 4-D Gaussian).
inline Eigen::Quaterniond randomQuat(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    q.normalize();
    return q;
}

}  // namespace stride::testing
