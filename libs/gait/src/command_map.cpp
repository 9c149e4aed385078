#include "stride/gait/command_map.hpp"

#include <algorithm>
#include <cmath>

#include "stride/gait/gait_command.hpp"

namespace stride::gait {
namespace {

// (1 - c |g_x|), clamped: the fraction of a side step or turn achieved at forward command g_x.
double axisGain(double loss_per_forward, double gx, const MetricCommandMapParams& p) {
    return std::clamp(1.0 - loss_per_forward * std::fabs(gx), p.min_axis_gain, p.max_axis_gain);
}

// The (v_g.y, v_g.z) part of the model at forward command g_x (command_map.hpp):
//   [vy; wz] = [a_yy a_yz; a_zy a_zz] [g_y; g_z] + [b_y; b_z]
struct LateralModel {
    double a_yy = 0, a_yz = 0, a_zy = 0, a_zz = 0, b_y = 0, b_z = 0;
};

LateralModel lateralModel(double gx, const MetricCommandMapParams& p) {
    LateralModel m;
    const bool fwd = gx >= 0.0;
    m.a_yy = p.max_sideways_m_s * axisGain(p.side_loss_per_forward, gx, p);
    m.a_zz = p.max_turn_rad_s;
    // The turn's gain and the couplings were measured walking forward only; backward walking
    // keeps the per-axis map (its yaw trim, yaw_drift_backward_rad_s, was tuned on it).
    if (fwd) {
        m.a_zz *= axisGain(p.turn_loss_per_forward, gx, p);
        m.a_yz = p.side_drift_per_forward_turn_m_s * gx;
        m.a_zy = p.yaw_drift_per_forward_side_rad_s * gx;
    }
    // Keep the system well conditioned: the couplings at most half the diagonal's product.
    const double cross = std::fabs(m.a_yz * m.a_zy), bound = 0.5 * m.a_yy * m.a_zz;
    if (cross > bound) {
        const double s = std::sqrt(bound / cross);
        m.a_yz *= s;
        m.a_zy *= s;
    }
    m.b_y = (fwd ? p.side_drift_forward_m_s : p.side_drift_backward_m_s) * gx;
    m.b_z = (fwd ? p.yaw_drift_forward_rad_s : p.yaw_drift_backward_rad_s) * gx;
    return m;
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
    // Cramer's rule on the 2x2 system (its determinant >= half the diagonal's product).
    const LateralModel m = lateralModel(g.x, p);
    const double ry = vy_m_s - m.b_y, rz = wz_rad_s - m.b_z;
    const double det = m.a_yy * m.a_zz - m.a_yz * m.a_zy;
    g.y = (ry * m.a_zz - m.a_yz * rz) / det;
    g.z = (m.a_yy * rz - m.a_zy * ry) / det;
    return g;
}

void toMetric(const GaitCommand& g, const MetricCommandMapParams& p, double& vx_m_s, double& vy_m_s,
              double& wz_rad_s) {
    vx_m_s = g.x >= 0.0 ? g.x * p.max_forward_m_s : g.x * p.max_backward_m_s;
    if (!p.combined) {
        vy_m_s = g.y * p.max_sideways_m_s;
        wz_rad_s = g.z * p.max_turn_rad_s;
        return;
    }
    const LateralModel m = lateralModel(g.x, p);
    vy_m_s = m.a_yy * g.y + m.a_yz * g.z + m.b_y;
    wz_rad_s = m.a_zy * g.y + m.a_zz * g.z + m.b_z;
}

}  // namespace stride::gait
