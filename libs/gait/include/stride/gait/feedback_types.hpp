// Common types and sign conventions of the direct fused angle feedback (fused-angle paper §V).
//
// Sign conventions (project frame: x forward, y left, z up):
//   - fused pitch theta > 0: trunk leans forward (rotation about +y); fused roll phi > 0: trunk
//     leans to the right (rotation about +x lifts the left side).
//   - "lat" = lateral plane = the paper's x subscripts (e_Px, e_Dx, ...), driven by fused roll;
//     "sag" = sagittal plane = the paper's y subscripts, driven by fused pitch.
//   - Feedback values (e of eq. 8) have the sign of the deviation: leaning further forward than
//     expected gives e_Py > 0.
//   - Corrective action activations (u_a of eq. 9) are positive when they tilt the robot back
//     towards negative fused angles, i.e. with all gains positive a positive deviation produces a
//     correcting action. feedback_actions.hpp maps activations to pose offsets in the project
//     frame.
//
// Gait phase convention (from the sign of eq. 15 together with the roll sign above): mu in
// (-pi, pi], one step = pi; the right leg touches down at mu = 0 and is the support leg for
// mu in (0, pi), the left leg touches down at mu = pi.
#pragma once

namespace stride::gait {

/// Fused angle deviations from the expected limit cycle: d_phi (roll) and d_theta (pitch), rad.
struct FusedDeviation {
    double roll_rad = 0.0;
    double pitch_rad = 0.0;
};

/// A pair of lateral (from roll, paper's x) and sagittal (from pitch, paper's y) values.
struct AxisPair {
    double lat = 0.0;
    double sag = 0.0;
};

enum class Leg { Left, Right };

}  // namespace stride::gait
