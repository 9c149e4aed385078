// The gait command of the central pattern generated gait (fused-angle paper §III-C): the
// dimensionless gait command velocity v_g = (x, y, z), nominally in [-1, 1] per axis, and its
// norm-, acceleration- and jerk-limiting. The mapping from the metric walking command (WALK_CMD)
// is command_map.hpp (per-axis gains calibrated in the simulator, plus the combined-command
// terms); commands beyond the gait's reach are cut by the norm limit.
#pragma once

#include "stride/gait/command_map.hpp"
#include "stride/math/filters.hpp"

namespace stride::gait {

/// Dimensionless gait command velocity: x forward, y left, z counter-clockwise.
struct GaitCommand {
    double x = 0.0, y = 0.0, z = 0.0;

    double norm() const;
};

struct GaitCommandLimiterParams {
    double max_norm = 1.0;         ///< 2-norm bound of v_g (scaled down onto it)
    double max_acc_x_per_s = 0.5;  ///< |d v_g.x / dt|, 1/s
    double max_acc_y_per_s = 0.5;
    double max_acc_z_per_s = 0.8;
    double max_jerk_per_s2 = 2.0;       ///< |d^2 v_g / dt^2| per axis, 1/s^2
    double decel_to_accel_ratio = 1.0;  ///< deceleration limit / acceleration limit

    template <class V>
    void describe(V& v) {
        v.param("max_norm", max_norm, {0.0, 2.0}, "1", "2-norm bound of v_g");
        v.param("max_acc_x_per_s", max_acc_x_per_s, {1e-3, 10.0}, "1/s", "|d v_g.x / dt|");
        v.param("max_acc_y_per_s", max_acc_y_per_s, {1e-3, 10.0}, "1/s", "|d v_g.y / dt|");
        v.param("max_acc_z_per_s", max_acc_z_per_s, {1e-3, 10.0}, "1/s", "|d v_g.z / dt|");
        v.param("max_jerk_per_s2", max_jerk_per_s2, {1e-3, 1e3}, "1/s^2",
                "|d^2 v_g / dt^2| per axis");
        v.param("decel_to_accel_ratio", decel_to_accel_ratio, {0.1, 10.0}, "1",
                "deceleration limit / acceleration limit");
    }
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
