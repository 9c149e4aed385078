#include "stride/gait/command_map.hpp"

#include <algorithm>
#include <cmath>

#include "stride/gait/gait_command.hpp"

namespace stride::gait {
namespace {

// (1 - c |g_x|), floored: the fraction of a side step or turn left at forward command g_x.
double axisGain(double loss_per_forward, double gx, const MetricCommandMapParams& p) {
    return std::max(1.0 - loss_per_forward * std::fabs(gx), p.min_axis_gain);
}

}  // namespace

GaitCommand toGaitCommand(double vx_m_s, double vy_m_s, double wz_rad_s,
                          const MetricCommandMapParams& p) {
    GaitCommand g;
    g.x = vx_m_s >= 0.0 ? vx_m_s / p.max_forward_m_s : vx_m_s / p.max_backward_m_s;
    if (!p.combined) {
        g.y = vy_m_s / p.max_sideways_m_s;
        g.z = wz_rad_s / p.max_turn_rad_s;
        return g;
    }
    const bool fwd = g.x >= 0.0;
    const double side_drift = (fwd ? p.side_drift_forward_m_s : p.side_drift_backward_m_s) * g.x;
    const double yaw_drift = (fwd ? p.yaw_drift_forward_rad_s : p.yaw_drift_backward_rad_s) * g.x;
    g.y = (vy_m_s - side_drift) / (p.max_sideways_m_s * axisGain(p.side_loss_per_forward, g.x, p));
    g.z = (wz_rad_s - yaw_drift) / (p.max_turn_rad_s * axisGain(p.turn_loss_per_forward, g.x, p));
    return g;
}

void toMetric(const GaitCommand& g, const MetricCommandMapParams& p, double& vx_m_s, double& vy_m_s,
              double& wz_rad_s) {
    vx_m_s = g.x >= 0.0 ? g.x * p.max_forward_m_s : g.x * p.max_backward_m_s;
    vy_m_s = g.y * p.max_sideways_m_s;
    wz_rad_s = g.z * p.max_turn_rad_s;
    if (!p.combined) return;
    const bool fwd = g.x >= 0.0;
    vy_m_s = vy_m_s * axisGain(p.side_loss_per_forward, g.x, p) +
             (fwd ? p.side_drift_forward_m_s : p.side_drift_backward_m_s) * g.x;
    wz_rad_s = wz_rad_s * axisGain(p.turn_loss_per_forward, g.x, p) +
               (fwd ? p.yaw_drift_forward_rad_s : p.yaw_drift_backward_rad_s) * g.x;
}

}  // namespace stride::gait
