// The gait command of the central pattern generated gait (fused-angle paper §III-C): the
// dimensionless gait command velocity v_g = (x, y, z), nominally in [-1, 1] per axis, its mapping
// from the metric walking command (WALK_CMD), and its norm-, acceleration- and jerk-limiting.
//
// Mapping (linear per axis): v_g.x = vx / max_forward_m_s (vx >= 0) or vx / max_backward_m_s,
// v_g.y = vy / max_sideways_m_s, v_g.z = wz / max_turn_rad_s. The maxima are the speeds the
// open-loop gait achieves at |v_g| = 1 on that axis, calibrated in the simulator
// (tests/integration/test_walking.cpp prints commanded vs achieved velocity); commands beyond them
// are cut by the norm limit.
#pragma once

#include "stride/math/filters.hpp"

namespace stride::gait {

/// Dimensionless gait command velocity: x forward, y left, z counter-clockwise.
struct GaitCommand {
    double x = 0.0, y = 0.0, z = 0.0;

    double norm() const;
};

struct MetricCommandMapParams {
    double max_forward_m_s = 0.20;   ///< achieved vx at v_g.x = +1
    double max_backward_m_s = 0.17;  ///< achieved |vx| at v_g.x = -1
    double max_sideways_m_s = 0.09;  ///< achieved |vy| at |v_g.y| = 1
    double max_turn_rad_s = 0.28;    ///< achieved |wz| at |v_g.z| = 1
};

/// WALK_CMD (m/s, m/s, rad/s) -> v_g (unlimited; the limiter applies the norm bound).
GaitCommand toGaitCommand(double vx_m_s, double vy_m_s, double wz_rad_s,
                          const MetricCommandMapParams& p);
/// v_g -> the metric velocity it nominally produces (inverse of toGaitCommand).
void toMetric(const GaitCommand& g, const MetricCommandMapParams& p, double& vx_m_s, double& vy_m_s,
              double& wz_rad_s);

struct GaitCommandLimiterParams {
    double max_norm = 1.0;         ///< 2-norm bound of v_g (scaled down onto it)
    double max_acc_x_per_s = 0.5;  ///< |d v_g.x / dt|, 1/s
    double max_acc_y_per_s = 0.5;
    double max_acc_z_per_s = 0.8;
    double max_jerk_per_s2 = 2.0;       ///< |d^2 v_g / dt^2| per axis, 1/s^2
    double decel_to_accel_ratio = 1.0;  ///< deceleration limit / acceleration limit
};

/// Norm limit, then per axis the jerk-limited rate limiter (stride::math::RateLimiter): the
/// limited command is C1 in time (its rate is continuous).
class GaitCommandLimiter {
  public:
    explicit GaitCommandLimiter(const GaitCommandLimiterParams& p = {});

    /// Norm-limits `target`, advances by dt and returns the limited command.
    const GaitCommand& update(const GaitCommand& target, double dt_s);
    const GaitCommand& value() const { return value_; }
    /// d v_g / dt of the last update.
    GaitCommand rate() const;
    void reset(const GaitCommand& value = {});
    static GaitCommand normLimited(const GaitCommand& g, double max_norm);

  private:
    GaitCommandLimiterParams p_;
    math::RateLimiter x_, y_, z_;
    GaitCommand value_;
};

}  // namespace stride::gait
