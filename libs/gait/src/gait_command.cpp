#include "stride/gait/gait_command.hpp"

#include <cmath>

namespace stride::gait {

double GaitCommand::norm() const {
    return std::sqrt(x * x + y * y + z * z);
}

namespace {
math::RateLimiter::Params rl(double acc, const GaitCommandLimiterParams& p) {
    math::RateLimiter::Params r;
    r.max_rate_per_s = acc;
    r.max_rate_change_per_s2 = p.max_jerk_per_s2;
    r.decel_to_accel_ratio = p.decel_to_accel_ratio;
    return r;
}
}  // namespace

GaitCommandLimiter::GaitCommandLimiter(const GaitCommandLimiterParams& p)
    : p_(p),
      x_(rl(p.max_acc_x_per_s, p)),
      y_(rl(p.max_acc_y_per_s, p)),
      z_(rl(p.max_acc_z_per_s, p)) {}

GaitCommand GaitCommandLimiter::normLimited(const GaitCommand& g, double max_norm) {
    const double n = g.norm();
    if (!(n > max_norm) || n <= 0.0) return g;
    const double s = max_norm / n;  // scale onto the bound (not by 1 / n)
    return {g.x * s, g.y * s, g.z * s};
}

const GaitCommand& GaitCommandLimiter::update(const GaitCommand& target, double dt_s) {
    const GaitCommand t = normLimited(target, p_.max_norm);
    value_.x = x_.update(t.x, dt_s);
    value_.y = y_.update(t.y, dt_s);
    value_.z = z_.update(t.z, dt_s);
    return value_;
}

GaitCommand GaitCommandLimiter::rate() const {
    return {x_.rate(), y_.rate(), z_.rate()};
}

void GaitCommandLimiter::reset(const GaitCommand& value) {
    x_.reset(value.x);
    y_.reset(value.y);
    z_.reset(value.z);
    value_ = value;
}

}  // namespace stride::gait
