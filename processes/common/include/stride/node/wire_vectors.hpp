#pragma once
// Eigen vectors and quaternions to and from the fixed-size double arrays of the LCM types
// (quaternions as w, x, y, z: docs/CONTRIBUTING-helpers.md).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace stride::node {

inline Eigen::Vector3d v3(const double* p) {
    return Eigen::Vector3d(p[0], p[1], p[2]);
}
inline void put2(const Eigen::Vector2d& v, double* out) {
    out[0] = v.x();
    out[1] = v.y();
}
inline void put3(const Eigen::Vector3d& v, double* out) {
    for (int i = 0; i < 3; ++i) out[i] = v[i];
}
// A joint-indexed Eigen vector as an LCM variable-length array.
inline std::vector<double> toVector(const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
}
inline void putQ(const Eigen::Quaterniond& q, double* out) {
    out[0] = q.w();
    out[1] = q.x();
    out[2] = q.y();
    out[3] = q.z();
}

}  // namespace stride::node
