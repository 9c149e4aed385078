#include "stride/actuation/drive_friction.hpp"

#include <cmath>

#include "stride/actuation/actuator_control.hpp"

namespace stride::actuation {

double frictionMagnitude(const DriveFriction& f, double velocity_rad_s) {
    const double beta = stribeckBeta(velocity_rad_s, f.stribeck_rad_s);
    return f.viscous_nm_s_rad * std::abs(velocity_rad_s) + f.coulomb_nm * (1.0 - beta) +
           f.static_nm * beta;
}

double signedFriction(const DriveFriction& f, double velocity_rad_s) {
    const double s = (velocity_rad_s > 0.0) ? 1.0 : (velocity_rad_s < 0.0 ? -1.0 : 0.0);
    return s * frictionMagnitude(f, velocity_rad_s);
}

}  // namespace stride::actuation
