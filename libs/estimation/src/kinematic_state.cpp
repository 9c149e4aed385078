#include "stride/estimation/kinematic_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "stride/math/fused_angles.hpp"

namespace stride::estimation {

namespace {
void require(bool ok, const char* field, const char* what) {
    if (!ok) {
        throw std::invalid_argument(std::string("KinematicStateParams.") + field + ": " + what);
    }
}
}  // namespace

void validate(const KinematicStateParams& p) {
    require(std::isfinite(p.gravity_m_s2) && p.gravity_m_s2 > 0, "gravity_m_s2", "must be > 0");
    require(std::isfinite(p.com_height_m), "com_height_m", "must be finite (<= 0: from the pose)");
    require(std::isfinite(p.sole_below_ankle_m), "sole_below_ankle_m", "must be finite");
    require(std::isfinite(p.support_hysteresis_m) && p.support_hysteresis_m >= 0,
            "support_hysteresis_m", "must be >= 0");
    require(std::isfinite(p.contact_height_m) && p.contact_height_m >= 0, "contact_height_m",
            "must be >= 0");
    require(std::isfinite(p.velocity_time_constant_s) && p.velocity_time_constant_s >= 0,
            "velocity_time_constant_s", "must be >= 0");
    require(std::isfinite(p.max_dt_s) && p.max_dt_s > 0, "max_dt_s", "must be > 0");
}

KinematicState::KinematicState(const model::RobotModel& model, const KinematicStateParams& params,
                               const Eigen::VectorXd& nominal_q, const std::string& left_foot_link,
                               const std::string& right_foot_link)
    : model_(model), params_(params) {
    validate(params_);
    left_ = model_.linkIndex(left_foot_link);
    right_ = model_.linkIndex(right_foot_link);
    if (nominal_q.size() != model_.numDofs()) {
        throw std::invalid_argument("KinematicState: nominal_q has " +
                                    std::to_string(nominal_q.size()) + " entries, the model " +
                                    std::to_string(model_.numDofs()) + " joints");
    }
    z0_ = params_.com_height_m;
    if (z0_ <= 0) {
        // Nominal pose with the trunk upright: CoM height above the lower sole.
        const Eigen::Vector3d sole(0, 0, -params_.sole_below_ankle_m);
        const double zl = (model_.linkPose(nominal_q, left_) * sole).z();
        const double zr = (model_.linkPose(nominal_q, right_) * sole).z();
        z0_ = model_.centerOfMass(nominal_q).z() - std::min(zl, zr);
    }
    if (!(z0_ > 0)) {
        throw std::invalid_argument(
            "KinematicState: CoM height z0 of the nominal pose is not above the soles; set "
            "com_height_m or check the nominal pose");
    }
    omega0_ = std::sqrt(params_.gravity_m_s2 / z0_);  // LIPM natural frequency
    out_.omega0_rad_s = omega0_;
}

void KinematicState::reset() {
    have_prev_ = false;
    out_ = KinematicStateOutput{};
    out_.omega0_rad_s = omega0_;
}

Eigen::Matrix3d KinematicState::tiltRotation(const Eigen::Quaterniond& trunk_orientation) {
    const Eigen::Quaterniond q = trunk_orientation.normalized();
    const double psi = math::fusedFromQuat(q).fused_yaw;
    return Eigen::AngleAxisd(-psi, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
           q.toRotationMatrix();
}

const KinematicStateOutput& KinematicState::update(double dt_s, const Eigen::VectorXd& q,
                                                   const Eigen::Quaterniond& trunk_orientation) {
    if (q.size() != model_.numDofs()) {
        throw std::invalid_argument("KinematicState::update: q has " + std::to_string(q.size()) +
                                    " entries, the model " + std::to_string(model_.numDofs()));
    }
    const Eigen::Matrix3d R = tiltRotation(trunk_orientation);
    const Eigen::Vector3d sole_pt(0, 0, -params_.sole_below_ankle_m);
    const auto fk = model_.forwardKinematics(q);
    const Eigen::Vector3d sole[2] = {R * (fk[static_cast<std::size_t>(left_)] * sole_pt),
                                     R * (fk[static_cast<std::size_t>(right_)] * sole_pt)};
    const Eigen::Vector3d com = R * model_.centerOfMass(q);

    // Support foot: the lower sole, with hysteresis.
    const common::Side other = common::opposite(out_.support_foot);
    const std::size_t other_of_current = common::index(other);
    const std::size_t cur = common::index(out_.support_foot);
    if (!out_.valid) {
        out_.support_foot = sole[0].z() <= sole[1].z() ? common::Side::kLeft : common::Side::kRight;
    } else if (sole[other_of_current].z() < sole[cur].z() - params_.support_hysteresis_m) {
        out_.support_foot = other;
    }
    const int s = static_cast<int>(common::index(out_.support_foot));
    const double lowest = std::min(sole[0].z(), sole[1].z());
    out_.contact_left = sole[0].z() - lowest <= params_.contact_height_m;
    out_.contact_right = sole[1].z() - lowest <= params_.contact_height_m;

    const Eigen::Vector3d pos = com - sole[s];
    const bool have_dt = have_prev_ && std::isfinite(dt_s) && dt_s > 0 && dt_s <= params_.max_dt_s;
    if (have_dt) {
        // Both samples relative to the current support sole: no jump at a support switch.
        const Eigen::Vector3d raw = (pos - (prev_com_ - prev_sole_[s])) / dt_s;
        const double tau = params_.velocity_time_constant_s;
        const double a = tau > 0 ? dt_s / (tau + dt_s) : 1.0;
        out_.com_vel_m_s += a * (raw - out_.com_vel_m_s);
    } else if (!have_prev_ || !(std::isfinite(dt_s) && dt_s == 0)) {
        out_.com_vel_m_s.setZero();  // first sample or a gap: restart
    }
    out_.com_pos_m = pos;
    out_.dcm_m.head<2>() =
        pos.head<2>() + out_.com_vel_m_s.head<2>() / omega0_;  // xi = x + xdot/w0
    out_.dcm_m.z() = pos.z();
    out_.omega0_rad_s = omega0_;
    out_.trunk_height_m = -sole[s].z();
    out_.sole_left_m = sole[0];
    out_.sole_right_m = sole[1];
    out_.sole_in_trunk_m[0] = fk[static_cast<std::size_t>(left_)] * sole_pt;
    out_.sole_in_trunk_m[1] = fk[static_cast<std::size_t>(right_)] * sole_pt;
    out_.valid = true;
    prev_com_ = com;
    prev_sole_[0] = sole[0];
    prev_sole_[1] = sole[1];
    have_prev_ = true;
    return out_;
}

}  // namespace stride::estimation
