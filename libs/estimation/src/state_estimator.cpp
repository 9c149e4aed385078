#include "stride/estimation/state_estimator.hpp"

#include <algorithm>
#include <stdexcept>

#include "stride/math/rotations.hpp"

namespace stride::estimation {

namespace {

ImuPipelineParams withImuPosition(ImuPipelineParams p, const StateEstimatorRobot& robot) {
    p.acceleration_compensation.filter.imu_position_m = robot.imu_position_m;
    return p;
}

KinematicStateParams withSole(KinematicStateParams p, const StateEstimatorRobot& robot) {
    p.sole_below_ankle_m = robot.sole_below_ankle_m;
    return p;
}

StanceFrameParams stanceParams(const StateEstimatorRobot& robot) {
    StanceFrameParams p;
    p.trunk_link = robot.trunk_link;
    p.sole_below_ankle_m = robot.sole_below_ankle_m;
    return p;
}

}  // namespace

StateEstimator::StateEstimator(const model::RobotModel& model, const StateEstimatorParams& params,
                               const StateEstimatorRobot& robot, const ImuCalibration& calibration)
    : params_(params),
      imu_(withImuPosition(params.imu, robot), calibration),
      kinematics_(model, withSole(params.kinematics, robot), robot.halt_q),
      stance_frame_(model, stanceParams(robot)) {
    const double timeout_s = params_.imu.acceleration_compensation.gait_state_timeout_s;
    if (!(timeout_s > 0.0 && timeout_s <= 1e6))
        throw std::invalid_argument(
            "AccelerationCompensationSettings.gait_state_timeout_s must be in (0, 1e6] s");
    gait_state_timeout_us_ = static_cast<int64_t>(1e6 * timeout_s);
    out_.q = robot.halt_q;
    out_.qd = Eigen::VectorXd::Zero(robot.halt_q.size());
}

bool StateEstimator::compensating(int64_t sample_utime_us) const {
    const auto& ac = params_.imu.acceleration_compensation;
    if (!ac.filter.enabled) return false;
    if (!ac.only_while_walking) return true;
    return walking_seen_utime_us_ >= 0 &&
           sample_utime_us - walking_seen_utime_us_ <= gait_state_timeout_us_;
}

void StateEstimator::applyJointStates(int64_t now_us) {
    std::stable_sort(pending_joints_.begin(), pending_joints_.end(),
                     [](const JointStateSample& a, const JointStateSample& b) {
                         return a.utime_us < b.utime_us;
                     });
    const auto n = out_.q.size();
    std::size_t used = 0;
    for (; used < pending_joints_.size() && pending_joints_[used].utime_us < now_us; ++used) {
        const auto& m = pending_joints_[used];
        const std::size_t k_end =
            std::min({m.index.size(), m.position_rad.size(), m.velocity_rad_s.size()});
        for (std::size_t k = 0; k < k_end; ++k) {
            const int i = m.index[k];
            if (i < 0 || i >= n) continue;
            out_.q[i] = m.position_rad[k];
            out_.qd[i] = m.velocity_rad_s[k];
        }
        out_.have_joints = true;
    }
    pending_joints_.erase(pending_joints_.begin(),
                          pending_joints_.begin() + static_cast<std::ptrdiff_t>(used));
}

const StateEstimatorOutput& StateEstimator::step(const StateEstimatorInput& in) {
    out_.calibration_events.clear();
    out_.imu_samples = 0;
    out_.compensated_samples = 0;
    for (const auto& g : in.gait_states) {
        if (g.walking) walking_seen_utime_us_ = g.utime_us;
    }
    for (const auto& m : in.imu) {
        const bool comp = compensating(m.utime_us);
        imu_.step(m, comp, out_.calibration_events);
        out_.source_utime_us = m.utime_us;
        ++out_.imu_samples;
        out_.compensated_samples += comp;
    }
    pending_joints_.insert(pending_joints_.end(), in.joint_states.begin(), in.joint_states.end());
    applyJointStates(in.now_us);
    const double dt =
        last_step_us_ < 0 ? 0.0 : 1e-6 * static_cast<double>(in.now_us - last_step_us_);
    last_step_us_ = in.now_us;

    const auto& att = imu_.attitude();
    const Eigen::Quaterniond qt = att.orientation();
    out_.utime_us = in.now_us;
    out_.orientation = qt;
    out_.fused = math::fusedFromQuat(qt);
    out_.angular_velocity_rad_s = att.angularVelocity();
    out_.gyro_bias_rad_s = imu_.toImuRaw(att.gyroBias());
    if (out_.have_joints) {
        const auto& k = kinematics_.update(dt, out_.q, qt);
        // For the next step's IMU samples (the joint state lags the IMU by a step anyway).
        imu_.kinematicAcceleration().update(dt, k.sole_in_trunk_m,
                                            k.sole_left_m.z() <= k.sole_right_m.z() ? 0 : 1);
        out_.kinematics = k;
        if (params_.stance_frame.enabled) {
            StanceFrameInput si;
            si.q = out_.q;
            si.qd = out_.qd;
            si.odom_from_trunk = qt;
            si.stance = k.support_foot;
            out_.stance = stance_frame_.update(si);
            out_.have_stance = true;
        }
    }
    out_.omega0_rad_s = kinematics_.omega0();
    out_.converged = att.converged();
    out_.calibration_running = imu_.runningCalibration();
    const auto& base = imu_.baseline();
    out_.baseline_orientation = base.orientation();
    out_.baseline_fused = math::fusedFromQuat(out_.baseline_orientation);
    out_.baseline_gyro_bias_rad_s = imu_.toImuRaw(base.gyroBias());
    return out_;
}

StateEstimatorRobotFile stateEstimatorRobot(const robot::RobotYaml& robot) {
    StateEstimatorRobotFile f;
    const auto& rpy = robot.imu.rpy_rad;
    f.nominal_imu_to_trunk = math::quatFromEuler({rpy[2], rpy[1], rpy[0]});
    const auto& p = robot.imu.position_m;
    auto& geo = f.geometry;
    geo.imu_position_m = Eigen::Vector3d(p[0], p[1], p[2]);
    geo.sole_below_ankle_m = robot.body.sole_below_ankle_m;
    geo.trunk_link = robot.body.trunk_link;
    return f;
}

}  // namespace stride::estimation
