// Plain complementary filter: the accuracy baseline for AttitudeEstimator.
//
// The classic "alpha filter" on orientations: the gyro (minus a fixed, externally supplied bias)
// is integrated exactly over each step, then the result is pulled towards the accelerometer tilt
// by the fraction k = dt / (tau + dt) = 1 - alpha (a slerp). As in AttitudeEstimator the
// accelerometer target keeps the current fused yaw, so it only corrects pitch and roll. There is no
// bias estimation: an uncorrected gyro bias b leaves a steady tilt error of about |b| tau.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/math/fused_angles.hpp"

namespace stride::estimation {

struct ComplementaryFilterParams {
    double time_constant_s = 0.5;    ///< tau: crossover between gyro and accelerometer
                                     ///< (alpha = 0.98 at 100 Hz)
    double min_acc_norm_m_s2 = 1.0;  ///< |a| below this: gyro only
    double max_dt_s = 0.1;           ///< longer steps are clamped

    // The key of the state_estimator config section baseline (common::readParams).
    template <class V>
    void describe(V& v) {
        v.param("time_constant_s", time_constant_s, {1e-3, 100.0}, "s",
                "tau, crossover between gyro and accelerometer");
    }
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const ComplementaryFilterParams& p);

struct ComplementaryFilterCounters {
    std::uint64_t updates = 0;
    std::uint64_t skipped = 0;            ///< bad dt or gyro: state unchanged
    std::uint64_t no_acc_correction = 0;  ///< bad or too small accelerometer: gyro only
    std::uint64_t clamped_dt = 0;
};

class ComplementaryFilter {
  public:
    explicit ComplementaryFilter(const ComplementaryFilterParams& params = {});

    void reset(const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity(),
               const Eigen::Vector3d& gyro_bias_rad_s = Eigen::Vector3d::Zero());

    /// Same inputs as AttitudeEstimator::update. Returns false if the sample was skipped.
    bool update(double dt_s, const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& acc_m_s2);

    const Eigen::Quaterniond& orientation() const { return q_; }
    math::FusedAngles fusedAngles() const { return math::fusedFromQuat(q_); }
    /// Fixed bias subtracted from the gyro (never estimated here).
    void setGyroBias(const Eigen::Vector3d& gyro_bias_rad_s) { bias_ = gyro_bias_rad_s; }
    const Eigen::Vector3d& gyroBias() const { return bias_; }
    const ComplementaryFilterCounters& counters() const { return counters_; }

  private:
    ComplementaryFilterParams params_;
    Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
    Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
    ComplementaryFilterCounters counters_;
};

}  // namespace stride::estimation
