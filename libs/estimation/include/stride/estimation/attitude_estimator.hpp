// Attitude estimator of the fused-angle paper §IV: the nonlinear passive complementary filter of
// Mahony et al. (2008) in the form of Allgeuer's attitude_estimator, on gyro + accelerometer only.
//
// Per update (dt, gyro w_y, acc a):
//  1. Quick learning: lambda += dt / T_QL (clamped to [0, 1]); Kp = lambda Kp + (1 - lambda)
//  Kp_quick,
//     Ti likewise, so the filter starts with high gains and relaxes to the nominal ones.
//  2. Measurement quaternion Qy: the tilt that makes world z appear along a/|a|, combined with the
//     *current estimate's* fused yaw (acc-only mode "fused yaw"): the accelerometer corrects pitch
//     and roll only and can never rotate the estimate about the vertical; yaw is carried by the
//     gyro alone (and drifts with the unobservable vertical bias component).
//  3. Error Q~ = conj(Qhat) * Qy; correction rate w = 2 Kp Q~w Q~v (body frame, = Kp sin(err)
//  axis).
//  4. Bias: bhat -= dt / (2 Ti) (w + w_prev)  (trapezoidal integral of -Ki w_mes, Ki = Kp / Ti).
//  5. omega = w_y - bhat + w;  Qhat += dt/2 (dQ + dQ_prev), dQ = 1/2 Qhat * (0, omega);
//  renormalise.
// Orientation convention: Qhat maps body (IMU or trunk, whichever frame the samples are in)
// coordinates to world coordinates; a reads +g along world z at rest.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/math/fused_angles.hpp"

namespace stride::estimation {

struct AttitudeEstimatorParams {
    double kp_per_s = 2.2;         ///< Kp, nominal proportional gain (rad/s per rad of error)
    double ti_s = 2.65;            ///< Ti, nominal integral time; Ki = Kp / Ti. inf: no bias
                                   ///< learning (the robot's yaw estimator uses Ti = 1e12)
    double kp_quick_per_s = 10.0;  ///< Kp during quick learning (start-up)
    double ti_quick_s = 1.25;      ///< Ti during quick learning
    double quick_learning_time_s =
        3.0;                         ///< T_QL: time to blend from quick to nominal gains; 0: off
    double min_acc_norm_m_s2 = 1.0;  ///< |a| below this (free fall, dead sensor): no correction
    /// Accelerometer trust band: the correction is weighted by max(0, 1 - ||a| - g| / band), so
    /// foot impacts (|a| well off g for tens of ms, with a consistent horizontal component) do not
    /// bias the tilt while walking. 0: off (full trust at any |a| >= min_acc_norm_m_s2).
    double acc_trust_band_m_s2 = 0.0;
    double gravity_m_s2 = 9.80665;  ///< g of the trust band
    double max_dt_s = 0.1;          ///< longer steps (stalls, dropped samples) are clamped

    // The keys of the state_estimator config section attitude (common::readParams).
    template <class V>
    void describe(V& v) {
        v.param("kp_per_s", kp_per_s, {0.0, 100.0}, "1/s", "Kp, nominal proportional gain");
        v.param("ti_s", ti_s, {1e-3, 1e12}, "s",
                "Ti, nominal integral time (Ki = Kp / Ti); 1e12: no bias learning");
        v.param("kp_quick_per_s", kp_quick_per_s, {0.0, 100.0}, "1/s",
                "Kp during quick learning (start-up)");
        v.param("ti_quick_s", ti_quick_s, {1e-3, 1e12}, "s", "Ti during quick learning");
        v.param("quick_learning_time_s", quick_learning_time_s, {0.0, 60.0}, "s",
                "T_QL: blend from the quick to the nominal gains; 0: off");
        v.param("acc_trust_band_m_s2", acc_trust_band_m_s2, {0.0, 100.0}, "m/s^2",
                "accelerometer weight 1 - ||a| - g| / band (foot impacts ignored); 0: off");
    }
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const AttitudeEstimatorParams& p);

enum class AttitudeUpdate {
    kFull,      ///< gyro integrated and accelerometer correction applied
    kGyroOnly,  ///< accelerometer zero / non-finite / too small: gyro integration only
    kSkipped,   ///< dt <= 0 or not finite, or gyro not finite: state unchanged
};

struct AttitudeEstimatorCounters {
    std::uint64_t updates = 0;            ///< kFull + kGyroOnly
    std::uint64_t skipped_bad_dt = 0;     ///< dt <= 0 or not finite
    std::uint64_t skipped_bad_gyro = 0;   ///< gyro not finite
    std::uint64_t no_acc_correction = 0;  ///< kGyroOnly updates
    std::uint64_t clamped_dt = 0;         ///< dt > max_dt_s
    std::uint64_t degenerate_resets = 0;  ///< quaternion norm collapsed (never in normal use)
};

class AttitudeEstimator {
  public:
    /// Throws std::invalid_argument on bad params (see validate()).
    explicit AttitudeEstimator(const AttitudeEstimatorParams& params = {});

    /// Changes gains without touching the state.
    void setParams(const AttitudeEstimatorParams& params);
    const AttitudeEstimatorParams& params() const { return params_; }

    /// Restarts from `orientation` (normalised) and `gyro_bias_rad_s`; quick learning restarts
    /// unless `quick_learning` is false. Counters are kept.
    void reset(const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity(),
               const Eigen::Vector3d& gyro_bias_rad_s = Eigen::Vector3d::Zero(),
               bool quick_learning = true);

    /// One filter step with the samples taken `dt_s` after the previous ones.
    /// gyro in rad/s, acc in m/s^2 (specific force), both in the body frame.
    AttitudeUpdate update(double dt_s, const Eigen::Vector3d& gyro_rad_s,
                          const Eigen::Vector3d& acc_m_s2);

    /// Estimated orientation, world <- body, unit, w >= 0 not guaranteed.
    const Eigen::Quaterniond& orientation() const { return q_hat_; }
    math::FusedAngles fusedAngles() const { return math::fusedFromQuat(q_hat_); }
    /// Estimated gyro bias (rad/s, body frame): gyro - bias is the angular velocity.
    const Eigen::Vector3d& gyroBias() const { return bias_; }
    /// Overrides the bias estimate, e.g. from the gyro bias auto-calibration.
    void setGyroBias(const Eigen::Vector3d& gyro_bias_rad_s) { bias_ = gyro_bias_rad_s; }
    /// Bias-corrected angular velocity of the last update (rad/s, body frame), without the
    /// feedback term.
    const Eigen::Vector3d& angularVelocity() const { return omega_; }

    /// Quick learning progress lambda in [0, 1]; 1 = nominal gains reached.
    double quickLearningProgress() const { return lambda_; }
    bool converged() const { return lambda_ >= 1.0; }
    /// Gains used by the last update (blend of quick and nominal).
    double currentKp() const { return kp_; }
    double currentTi() const { return ti_; }

    const AttitudeEstimatorCounters& counters() const { return counters_; }

  private:
    AttitudeEstimatorParams params_;
    Eigen::Quaterniond q_hat_ = Eigen::Quaterniond::Identity();
    Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d w_prev_ = Eigen::Vector3d::Zero();   // previous correction rate (trapezoid)
    Eigen::Vector4d dq_prev_ = Eigen::Vector4d::Zero();  // previous dQ, Eigen coeff order xyzw
    bool has_history_ = false;  // false right after reset: first step is an Euler step
    double lambda_ = 0.0;
    double kp_ = 0.0;
    double ti_ = 0.0;
    AttitudeEstimatorCounters counters_;
};

}  // namespace stride::estimation
