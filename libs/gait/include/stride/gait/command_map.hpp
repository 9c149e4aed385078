// The metric command map of the central pattern generated gait: WALK_CMD (vx m/s, vy m/s,
// wz rad/s) -> the dimensionless gait command v_g (fused-angle paper §III-C), for single-axis and
// combined commands.
//
// Model of the achieved velocity at a gait command v_g (the map is its inverse):
//   vx = K_x v_g.x                                        (K_x forward or backward)
//   vy = K_y v_g.y (1 - c_yx |v_g.x|) + d_yx v_g.x           (side step lost to forward walking,
//                                                            and the lateral drift of walking)
//   wz = K_z v_g.z (1 - c_zx |v_g.x|) + d_zx v_g.x           (turn lost to forward walking, and
//                                                            the yaw drift of walking)
// with the drifts d separate for forward and backward walking. The per-axis gains K are the
// single-axis calibration (the speed at |v_g| = 1 on that axis). The map solves for v_g.x first,
// then v_g.y and v_g.z with the drift removed and the loss compensated; the loss factor is floored
// at min_axis_gain so that a fast forward command cannot ask for an unbounded side step or turn
// (the limiter's norm bound applies after the map).
//
// Calibration (Walking.MixProbe, tests/integration/test_walking.cpp, issue 19): the losses that
// issue 18 measured in 5 s segments (forward + left 30 %, forward + right turn 6 %) are
// transients that depend on the previous command, not a static loss: the same (0.12, 0, -0.1)
// turned at -0.115 rad/s from standing and at -0.006 after (0, 0.04, -0.15), and forward + left
// held for 10 s walked 0.082 / 0.039 m/s. So c_yx = c_zx = 0 and the forward drifts are 0 (within
// the tracking tolerance); the one static effect is the backward yaw drift, trimmed below.
#pragma once

namespace stride::gait {

struct GaitCommand;

struct MetricCommandMapParams {
    double max_forward_m_s = 0.20;   ///< K_x forward: achieved vx at v_g.x = +1
    double max_backward_m_s = 0.17;  ///< K_x backward: achieved |vx| at v_g.x = -1
    double max_sideways_m_s = 0.09;  ///< K_y: achieved |vy| at |v_g.y| = 1
    double max_turn_rad_s = 0.28;    ///< K_z: achieved |wz| at |v_g.z| = 1
    /// The combined-command terms below (false: the per-axis map only).
    bool combined = true;
    double side_loss_per_forward = 0.0;    ///< c_yx, per |v_g.x|
    double turn_loss_per_forward = 0.0;    ///< c_zx, per |v_g.x|
    double side_drift_forward_m_s = 0.0;   ///< d_yx for v_g.x > 0, m/s per unit v_g.x
    double side_drift_backward_m_s = 0.0;  ///< d_yx for v_g.x < 0, m/s per unit v_g.x
    double yaw_drift_forward_rad_s = 0.0;  ///< d_zx for v_g.x > 0, rad/s per unit v_g.x
    /// d_zx for v_g.x < 0, rad/s per unit v_g.x. Walking.Backward (-0.1 m/s, v_g.x = -0.588)
    /// turned +0.007 rad/s (counter-clockwise) with the per-axis map; the trim turns it back,
    /// to -0.002 .. -0.0015 rad/s, as long as it does not choose the first stepping leg
    /// (CpgParams::start_leg_deadband: with the right leg first the drift was -0.0105 rad/s).
    /// Not smooth in the trim: -0.0095 gave -0.0027 rad/s.
    double yaw_drift_backward_rad_s = -0.0119;
    double min_axis_gain = 0.3;  ///< floor of (1 - c |v_g.x|)

    template <class V>
    void describe(V& v) {
        v.param("max_forward_m_s", max_forward_m_s, {0.01, 2.0}, "m/s", "vx at v_g.x = +1");
        v.param("max_backward_m_s", max_backward_m_s, {0.01, 2.0}, "m/s", "|vx| at v_g.x = -1");
        v.param("max_sideways_m_s", max_sideways_m_s, {0.01, 2.0}, "m/s", "|vy| at |v_g.y| = 1");
        v.param("max_turn_rad_s", max_turn_rad_s, {0.01, 5.0}, "rad/s", "|wz| at |v_g.z| = 1");
        v.flag("combined", combined, "combined-command terms (cross-axis loss and drift)");
        v.param("side_loss_per_forward", side_loss_per_forward, {0.0, 5.0}, "1",
                "fraction of the side step lost per unit |v_g.x|");
        v.param("turn_loss_per_forward", turn_loss_per_forward, {0.0, 5.0}, "1",
                "fraction of the turn lost per unit |v_g.x|");
        v.param("side_drift_forward_m_s", side_drift_forward_m_s, {-0.2, 0.2}, "m/s",
                "lateral drift per unit forward v_g.x");
        v.param("side_drift_backward_m_s", side_drift_backward_m_s, {-0.2, 0.2}, "m/s",
                "lateral drift per unit backward v_g.x (v_g.x < 0)");
        v.param("yaw_drift_forward_rad_s", yaw_drift_forward_rad_s, {-0.5, 0.5}, "rad/s",
                "yaw drift per unit forward v_g.x");
        v.param("yaw_drift_backward_rad_s", yaw_drift_backward_rad_s, {-0.5, 0.5}, "rad/s",
                "yaw drift per unit backward v_g.x (v_g.x < 0)");
        v.param("min_axis_gain", min_axis_gain, {0.05, 1.0}, "1", "floor of the loss factor");
    }
};

/// WALK_CMD (m/s, m/s, rad/s) -> v_g (unlimited; the limiter applies the norm bound).
GaitCommand toGaitCommand(double vx_m_s, double vy_m_s, double wz_rad_s,
                          const MetricCommandMapParams& p);
/// v_g -> the metric velocity the model predicts (the inverse of toGaitCommand).
void toMetric(const GaitCommand& g, const MetricCommandMapParams& p, double& vx_m_s, double& vy_m_s,
              double& wz_rad_s);

}  // namespace stride::gait
