// Initial guess for the reference NLP: a LIPM-like walk (sinh / cosh centre of mass paths with the
// ZMP near the stance ankle), the torso upright at a constant hip height, the swing foot on a
// smooth arc; joint angles by damped least-squares inverse kinematics on the model, fitted with
// Bézier polynomials and made exactly periodic in position (α_0 = E α_M).
#pragma once

#include <Eigen/Core>

#include "gait_spec.hpp"
#include "stride/hzd/biped_roles.hpp"

namespace stride::hzd::tool {

struct InitialGuess {
    Eigen::MatrixXd alpha;  ///< n × (M+1)
    double duration_s = 0.0;
    double ik_residual = 0.0;  ///< worst pose error of the IK samples
};

InitialGuess makeInitialGuess(const model::RobotModel& model, const BipedRoles& roles,
                              int torso_link, const GaitSpec& spec);

}  // namespace stride::hzd::tool
