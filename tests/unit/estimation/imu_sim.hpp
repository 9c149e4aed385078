// Synthetic IMU data for the estimation tests: a scripted orientation trajectory with analytic
// body rates, and a MEMS IMU model (white noise, constant bias, gain error, mounting rotation).
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/estimation/gyro_bias_calibration.hpp"
#include "stride/math/rotations.hpp"

namespace stride::testing {

/// Gyro bias auto-calibration parameters for the 500 Hz ImuModel of these tests (the library's
/// defaults are those of the robots' 1 kHz IMU, whose accelerometer noise is larger).
inline estimation::GyroBiasAutoCalibrationParams biasParams500Hz() {
    estimation::GyroBiasAutoCalibrationParams p;
    p.nominal_rate_hz = 500.0;
    p.max_acc_std_m_s2 = 0.1;
    return p;
}

/// One scalar channel: piecewise quintic smoothsteps between waypoints plus sinusoids.
/// Value and derivative are analytic.
class Channel {
  public:
    struct Waypoint {
        double t_s;
        double value;
    };
    struct Sine {
        double amplitude;
        double freq_hz;
        double phase_rad;
    };

    Channel& to(double t_s, double value) {
        wps_.push_back({t_s, value});
        return *this;
    }
    Channel& sine(double amplitude, double freq_hz, double phase_rad = 0.0) {
        sines_.push_back({amplitude, freq_hz, phase_rad});
        return *this;
    }
    Channel& ramp(double rate) {
        ramp_ = rate;
        return *this;
    }

    double value(double t) const { return eval(t, false); }
    double rate(double t) const { return eval(t, true); }

  private:
    double eval(double t, bool deriv) const {
        double v = deriv ? ramp_ : ramp_ * t;
        if (!wps_.empty()) {
            if (t <= wps_.front().t_s) {
                v += deriv ? 0.0 : wps_.front().value;
            } else if (t >= wps_.back().t_s) {
                v += deriv ? 0.0 : wps_.back().value;
            } else {
                for (std::size_t i = 0; i + 1 < wps_.size(); ++i) {
                    const Waypoint& a = wps_[i];
                    const Waypoint& b = wps_[i + 1];
                    if (t < b.t_s) {
                        const double T = b.t_s - a.t_s, u = (t - a.t_s) / T, d = b.value - a.value;
                        // s(u) = 10u^3 - 15u^4 + 6u^5, s'(u) = 30u^2 (1 - u)^2
                        if (deriv)
                            v += d * 30.0 * u * u * (1 - u) * (1 - u) / T;
                        else
                            v += a.value + d * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
                        break;
                    }
                }
            }
        }
        for (const Sine& s : sines_) {
            const double w = 2.0 * std::numbers::pi * s.freq_hz;
            v += deriv ? s.amplitude * w * std::cos(w * t + s.phase_rad)
                       : s.amplitude * std::sin(w * t + s.phase_rad);
        }
        return v;
    }

    std::vector<Waypoint> wps_;
    std::vector<Sine> sines_;
    double ramp_ = 0.0;
};

/// Orientation world <- body = Rz(yaw) Ry(pitch) Rx(roll) from three channels.
struct EulerTrajectory {
    Channel yaw, pitch, roll;

    Eigen::Quaterniond orientation(double t) const {
        return stride::math::quatFromEuler({yaw.value(t), pitch.value(t), roll.value(t)});
    }
    /// Body-frame angular velocity from the ZYX Euler rates.
    Eigen::Vector3d bodyRate(double t) const {
        const double th = pitch.value(t), ph = roll.value(t);
        const double dps = yaw.rate(t), dth = pitch.rate(t), dph = roll.rate(t);
        return {dph - std::sin(th) * dps, std::cos(ph) * dth + std::sin(ph) * std::cos(th) * dps,
                -std::sin(ph) * dth + std::cos(ph) * std::cos(th) * dps};
    }
};

struct ImuModel {
    double gyro_noise_density_rad_s_sqrt_hz = 0.005;  // per-sample std = density / sqrt(dt)
    double acc_noise_std_m_s2 = 0.02;                 // per sample
    Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
    double gyro_gain = 1.0;  // raw = gain * true rate (a scale error of 1 / gain)
    double gravity_m_s2 = 9.80665;
    /// IMU mounting: v_trunk = imu_to_trunk * v_imu.
    Eigen::Quaterniond imu_to_trunk = Eigen::Quaterniond::Identity();
};

struct ImuSample {
    Eigen::Vector3d gyro;
    Eigen::Vector3d acc;
};

class ImuSim {
  public:
    ImuSim(const ImuModel& model, std::uint64_t seed) : m_(model), rng_(seed) {}

    /// Sample for the trunk orientation / body rate given, with linear acceleration
    /// `lin_acc_world` (m/s^2) at the IMU, for a sample period dt_s.
    ImuSample sample(const Eigen::Quaterniond& world_from_trunk, const Eigen::Vector3d& trunk_rate,
                     double dt_s, const Eigen::Vector3d& lin_acc_world = Eigen::Vector3d::Zero()) {
        const Eigen::Quaterniond trunk_to_imu = m_.imu_to_trunk.conjugate();
        const Eigen::Quaterniond world_from_imu = world_from_trunk * m_.imu_to_trunk;
        const double sg = m_.gyro_noise_density_rad_s_sqrt_hz / std::sqrt(dt_s);
        ImuSample s;
        s.gyro = m_.gyro_gain * (trunk_to_imu * trunk_rate) + m_.gyro_bias_rad_s +
                 Eigen::Vector3d(sg * n_(rng_), sg * n_(rng_), sg * n_(rng_));
        const Eigen::Vector3d f_world = lin_acc_world + Eigen::Vector3d(0, 0, m_.gravity_m_s2);
        s.acc = world_from_imu.conjugate() * f_world +
                m_.acc_noise_std_m_s2 * Eigen::Vector3d(n_(rng_), n_(rng_), n_(rng_));
        return s;
    }

    ImuModel& model() { return m_; }

  private:
    ImuModel m_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> n_{0.0, 1.0};
};

}  // namespace stride::testing
