#include "stride/planning/dcm_deadband.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "stride/math/smooth.hpp"

namespace stride::planning {

void validate(const DcmDeadbandParams& p) {
    for (const auto& [name, r] :
         {std::pair{"radius_x_m", p.radius_x_m}, {"radius_y_m", p.radius_y_m}})
        if (!std::isfinite(r) || r < 0.0)
            throw std::invalid_argument(std::string("DcmDeadbandParams.") + name +
                                        ": must be finite and >= 0");
}

DcmDeadband::DcmDeadband(const DcmDeadbandParams& params) : params_(params) {
    validate(params_);
}

Eigen::Vector2d DcmDeadband::apply(const Eigen::Vector2d& residual_m) const {
    if (!params_.enabled) return residual_m;
    return {math::smoothDeadband(residual_m.x(), params_.radius_x_m),
            math::smoothDeadband(residual_m.y(), params_.radius_y_m)};
}

}  // namespace stride::planning
