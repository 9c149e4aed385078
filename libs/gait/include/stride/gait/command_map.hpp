// The metric command map of the central pattern generated gait: WALK_CMD (vx m/s, vy m/s,
// wz rad/s) -> the dimensionless gait command v_g (fused-angle paper §III-C), for single-axis and
// combined commands.
//
// Model of the achieved velocity at a gait command v_g (the map is its inverse):
//   vx = K_x v_g.x                                          (K_x forward or backward)
//   vy = K_y v_g.y G_y + d_yx v_g.x + e_yxz v_g.x v_g.z        (side step lost to forward walking,
//                                                            the lateral drift of walking, and
//                                                            the sideways drift of a walking turn)
//   wz = K_z v_g.z G_z + d_zx v_g.x + e_zxy v_g.x v_g.y        (turn gained or lost with forward
//                                                            walking, the yaw drift of walking,
//                                                            and the yaw of a forward side step)
//   G = clamp(1 - c |v_g.x|, min_axis_gain, max_axis_gain)
// with G_z = 1 and e = 0 walking backward (measured forward only),
// and the drifts d separate for forward and backward walking. The per-axis gains K are the
// single-axis calibration (the speed at |v_g| = 1 on that axis). The map solves for v_g.x first,
// then (v_g.y, v_g.z) from the 2x2 linear system the couplings e make of the two equations; the
// clamp keeps a fast forward command from asking for an unbounded side step or turn (the
// limiter's norm bound applies after the map), and the couplings are scaled down where they
// would make that system near singular (|e_yxz e_zxy| v_g.x^2 <= K_y G_y K_z G_z / 2).
//
// Calibration (Walking.MixProbe, tests/integration/test_walking.cpp, issue 19): the losses that
// issue 18 measured in 5 s segments (forward + left 30 %, forward + right turn 6 %) are
// transients that depend on the previous command, not a static loss: the same (0.12, 0, -0.1)
// turned at -0.115 rad/s from standing and at -0.006 after (0, 0.04, -0.15). Held 10 s (last
// 2 s, per-axis map; C3, session 9): a turn while walking forward is 10..24 % faster than the
// same turn alone ((0.05, 0, +-0.15): 0.186 / -0.165; (0.12, 0, +-0.1): 0.115 / -0.123; alone
// (0, 0, 0.15): 0.156), about the same at v_g.x = 0.25 and 0.6, hence the gain rising with
// |v_g.x| and capped at max_axis_gain (c_zx < 0); forward walking alone does not turn ((0.1, 0,
// 0): 0.002..0.004 rad/s) but forward + side step does, with the side step's sign ((0.08, +-0.04,
// 0): +0.018 / -0.023 rad/s; (0, 0.04, 0) alone: 0.000), e_zxy; and a forward turn drifts
// to the side of the turn ((0.05, 0, +-0.15): +0.009 / -0.004 m/s, (0.12, 0, +-0.1):
// +0.009 / -0.004), e_yxz. The one static single-axis effect is the backward yaw drift, below.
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
    double side_loss_per_forward = 0.0;  ///< c_yx, per |v_g.x|
    /// c_zx, per |v_g.x|; negative: the turn gains with forward walking (see the calibration
    /// above: +17 % on average at v_g.x = 0.25 and 0.6, so a gain of 1 - c |v_g.x| capped at
    /// max_axis_gain = 1.17 from v_g.x = 0.17 on). Forward walking only (v_g.x > 0).
    double turn_loss_per_forward = -1.0;
    double side_drift_forward_m_s = 0.0;   ///< d_yx for v_g.x > 0, m/s per unit v_g.x
    double side_drift_backward_m_s = 0.0;  ///< d_yx for v_g.x < 0, m/s per unit v_g.x
    double yaw_drift_forward_rad_s = 0.0;  ///< d_zx for v_g.x > 0, rad/s per unit v_g.x
    /// d_zx for v_g.x < 0, rad/s per unit v_g.x. Walking.Backward (-0.1 m/s, v_g.x = -0.588)
    /// turned +0.007 rad/s (counter-clockwise) with the per-axis map; the trim turns it back,
    /// to -0.002 .. -0.0015 rad/s, as long as it does not choose the first stepping leg
    /// (CpgParams::start_leg_deadband: with the right leg first the drift was -0.0105 rad/s).
    /// Not smooth in the trim: -0.0095 gave -0.0027 rad/s.
    double yaw_drift_backward_rad_s = -0.0119;
    double min_axis_gain = 0.3;   ///< floor of (1 - c |v_g.x|)
    double max_axis_gain = 1.17;  ///< ceiling of (1 - c |v_g.x|)
    /// e_yxz, m/s per unit v_g.x v_g.z: (0.05, 0, 0.15) and (0.12, 0, 0.1) drift +0.009 m/s left
    /// (v_g.x v_g.z = 0.13, 0.21), their mirrors -0.004.
    double side_drift_per_forward_turn_m_s = 0.035;
    /// e_zxy, rad/s per unit v_g.x v_g.y: (0.08, +-0.04, 0) turn +0.018 / -0.023 rad/s
    /// (v_g.x v_g.y = +-0.18).
    double yaw_drift_per_forward_side_rad_s = 0.11;

    template <class V>
    void describe(V& v) {
        v.param("max_forward_m_s", max_forward_m_s, {0.01, 2.0}, "m/s", "vx at v_g.x = +1");
        v.param("max_backward_m_s", max_backward_m_s, {0.01, 2.0}, "m/s", "|vx| at v_g.x = -1");
        v.param("max_sideways_m_s", max_sideways_m_s, {0.01, 2.0}, "m/s", "|vy| at |v_g.y| = 1");
        v.param("max_turn_rad_s", max_turn_rad_s, {0.01, 5.0}, "rad/s", "|wz| at |v_g.z| = 1");
        v.flag("combined", combined, "combined-command terms (cross-axis loss and drift)");
        v.param("side_loss_per_forward", side_loss_per_forward, {0.0, 5.0}, "1",
                "fraction of the side step lost per unit |v_g.x|");
        v.param("turn_loss_per_forward", turn_loss_per_forward, {-5.0, 5.0}, "1",
                "fraction of the turn lost per unit |v_g.x| (negative: gained)");
        v.param("side_drift_forward_m_s", side_drift_forward_m_s, {-0.2, 0.2}, "m/s",
                "lateral drift per unit forward v_g.x");
        v.param("side_drift_backward_m_s", side_drift_backward_m_s, {-0.2, 0.2}, "m/s",
                "lateral drift per unit backward v_g.x (v_g.x < 0)");
        v.param("yaw_drift_forward_rad_s", yaw_drift_forward_rad_s, {-0.5, 0.5}, "rad/s",
                "yaw drift per unit forward v_g.x");
        v.param("yaw_drift_backward_rad_s", yaw_drift_backward_rad_s, {-0.5, 0.5}, "rad/s",
                "yaw drift per unit backward v_g.x (v_g.x < 0)");
        v.param("min_axis_gain", min_axis_gain, {0.05, 1.0}, "1", "floor of the loss factor");
        v.param("max_axis_gain", max_axis_gain, {1.0, 3.0}, "1", "ceiling of the loss factor");
        v.param("side_drift_per_forward_turn_m_s", side_drift_per_forward_turn_m_s, {-0.2, 0.2},
                "m/s", "lateral drift per unit v_g.x v_g.z (a turn while walking)");
        v.param("yaw_drift_per_forward_side_rad_s", yaw_drift_per_forward_side_rad_s, {-0.5, 0.5},
                "rad/s", "yaw drift per unit v_g.x v_g.y (a side step while walking)");
    }
};

/// WALK_CMD (m/s, m/s, rad/s) -> v_g (unlimited; the limiter applies the norm bound).
GaitCommand toGaitCommand(double vx_m_s, double vy_m_s, double wz_rad_s,
                          const MetricCommandMapParams& p);
/// v_g -> the metric velocity the model predicts (the inverse of toGaitCommand).
void toMetric(const GaitCommand& g, const MetricCommandMapParams& p, double& vx_m_s, double& vy_m_s,
              double& wz_rad_s);

}  // namespace stride::gait
