#include "stride/planning/lipm.hpp"

namespace stride::planning {

LipmState integrateLipm(const LipmState& s, const Eigen::Vector2d& cop, double omega, double dt_s,
                        const Eigen::Vector2d& external_acceleration_m_s2) {
    const Eigen::Vector2d u = cop - external_acceleration_m_s2 / (omega * omega);
    const double c = std::cosh(omega * dt_s);
    const double sh = std::sinh(omega * dt_s);
    const Eigen::Vector2d e = s.com_m - u;
    LipmState out;
    out.com_m = u + e * c + s.com_velocity_m_s * (sh / omega);
    out.com_velocity_m_s = e * (omega * sh) + s.com_velocity_m_s * c;
    return out;
}

}  // namespace stride::planning
