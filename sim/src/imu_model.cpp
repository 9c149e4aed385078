#include "stride/sim/imu_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "stride/math/rotations.hpp"

namespace stride::sim {

namespace {
void require(bool ok, const char* key, const char* reason) {
    if (!ok) {
        throw SimError(std::string("sim: IMU parameter '") + key + "' " + reason +
                       "; fix ImuParams (or the sim's imu section in its YAML)");
    }
}
bool finite3(const Eigen::Vector3d& v) {
    return v.allFinite();
}

}  // namespace

ImuParams ImuParams::ideal() {
    ImuParams p;
    p.mount_offset_rpy_rad.setZero();
    p.gyro_noise_density_rad_s_sqrt_hz = 0.0;
    p.gyro_bias_rad_s.setZero();
    p.gyro_bias_random_walk_rad_s_sqrt_s = 0.0;
    p.gyro_scale_low.setOnes();
    p.gyro_scale_high.setOnes();
    p.accel_noise_density_m_s2_sqrt_hz = 0.0;
    p.accel_bias_m_s2.setZero();
    return p;
}

void ImuParams::validate() const {
    require(finite3(mount_offset_rpy_rad), "mount_offset_rpy_rad", "must be finite");
    require(
        std::isfinite(gyro_noise_density_rad_s_sqrt_hz) && gyro_noise_density_rad_s_sqrt_hz >= 0,
        "gyro_noise_density_rad_s_sqrt_hz", "must be >= 0");
    require(finite3(gyro_bias_rad_s), "gyro_bias_rad_s", "must be finite");
    require(std::isfinite(gyro_bias_random_walk_rad_s_sqrt_s) &&
                gyro_bias_random_walk_rad_s_sqrt_s >= 0,
            "gyro_bias_random_walk_rad_s_sqrt_s", "must be >= 0");
    require(std::isfinite(gyro_scale_temperature_low_c) &&
                std::isfinite(gyro_scale_temperature_high_c) &&
                gyro_scale_temperature_high_c > gyro_scale_temperature_low_c,
            "gyro_scale_temperature_high_c", "must be finite and above ..._low_c");
    require(finite3(gyro_scale_low) && (gyro_scale_low.array() > 0).all(), "gyro_scale_low",
            "must be > 0");
    require(finite3(gyro_scale_high) && (gyro_scale_high.array() > 0).all(), "gyro_scale_high",
            "must be > 0");
    require(std::isfinite(gyro_range_rad_s) && gyro_range_rad_s > 0, "gyro_range_rad_s",
            "must be > 0");
    require(
        std::isfinite(accel_noise_density_m_s2_sqrt_hz) && accel_noise_density_m_s2_sqrt_hz >= 0,
        "accel_noise_density_m_s2_sqrt_hz", "must be >= 0");
    require(finite3(accel_bias_m_s2), "accel_bias_m_s2", "must be finite");
    require(std::isfinite(accel_range_m_s2) && accel_range_m_s2 > 0, "accel_range_m_s2",
            "must be > 0");
    require(std::isfinite(temperature_initial_c), "temperature_initial_c", "must be finite");
    require(std::isfinite(temperature_final_c), "temperature_final_c", "must be finite");
    require(std::isfinite(temperature_time_constant_s) && temperature_time_constant_s >= 0,
            "temperature_time_constant_s", "must be >= 0");
}

ImuModel::ImuModel(const ImuParams& params, std::uint64_t seed)
    : params_(params),
      rng_(seed),
      mount_offset_(
          math::quatFromEuler({params.mount_offset_rpy_rad.z(), params.mount_offset_rpy_rad.y(),
                               params.mount_offset_rpy_rad.x()})),
      gyro_bias_(params.gyro_bias_rad_s),
      temperature_(params.temperature_initial_c),
      temperature_final_(params.temperature_final_c) {
    params_.validate();
}

Eigen::Vector3d ImuModel::scaleAtTemperature(const ImuParams& p, double temperature_c) {
    const double lo = p.gyro_scale_temperature_low_c;
    const double hi = p.gyro_scale_temperature_high_c;
    const double u = std::clamp((temperature_c - lo) / (hi - lo), 0.0, 1.0);
    return p.gyro_scale_low + u * (p.gyro_scale_high - p.gyro_scale_low);
}

Eigen::Vector3d ImuModel::gyroScale() const {
    return scale_override_ ? *scale_override_ : scaleAtTemperature(params_, temperature_);
}

void ImuModel::setTemperature(double temperature_c) {
    temperature_ = temperature_c;
    temperature_final_ = temperature_c;
}

ImuReading ImuModel::sample(const Eigen::Vector3d& omega_sensor_rad_s,
                            const Eigen::Vector3d& specific_force_sensor_m_s2, double time_s,
                            double dt_s) {
    const ImuParams& p = params_;
    if (p.temperature_time_constant_s > 0.0) {
        temperature_ += (temperature_final_ - temperature_) *
                        (1.0 - std::exp(-dt_s / p.temperature_time_constant_s));
    }
    // Random draws happen in a fixed order and number per sample, whatever the parameters, so
    // that changing one noise level leaves the other sequences unchanged.
    Eigen::Vector3d walk, gyro_noise, accel_noise;
    for (int i = 0; i < 3; ++i) walk[i] = rng_.normal();
    for (int i = 0; i < 3; ++i) gyro_noise[i] = rng_.normal();
    for (int i = 0; i < 3; ++i) accel_noise[i] = rng_.normal();

    gyro_bias_ += p.gyro_bias_random_walk_rad_s_sqrt_s * std::sqrt(dt_s) * walk;
    const double rate_sqrt = std::sqrt(1.0 / dt_s);

    ImuReading r;
    r.seq = ++seq_;
    r.time_s = time_s;
    r.temperature_c = temperature_;
    r.gyro_rad_s = gyroScale().cwiseProduct(omega_sensor_rad_s) + gyro_bias_ +
                   p.gyro_noise_density_rad_s_sqrt_hz * rate_sqrt * gyro_noise;
    r.accel_m_s2 = specific_force_sensor_m_s2 + p.accel_bias_m_s2 +
                   p.accel_noise_density_m_s2_sqrt_hz * rate_sqrt * accel_noise;
    r.gyro_rad_s = r.gyro_rad_s.cwiseMax(-p.gyro_range_rad_s).cwiseMin(p.gyro_range_rad_s);
    r.accel_m_s2 = r.accel_m_s2.cwiseMax(-p.accel_range_m_s2).cwiseMin(p.accel_range_m_s2);
    return r;
}

}  // namespace stride::sim
