// state_estimator: IMU + JOINT_STATE -> EST_STATE. The attitude filter runs on every IMU sample
// (its own rate, dt from the samples' time stamps); EST_STATE is published at the loop rate.

#include <stride/est_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_state_t.hpp>

#include <Eigen/Geometry>

#include "stride/estimation/attitude_estimator.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"

namespace {

using namespace stride;

std::string checkImu(const imu_t& m) {
    if (!node::allFinite(m.gyro_rad_s, 3) || !node::allFinite(m.accel_m_s2, 3) ||
        !std::isfinite(m.temperature_c))
        return "nan";
    for (double g : m.gyro_rad_s) {
        if (std::abs(g) > 50.0) return "range";  // beyond any MEMS gyro's full scale
    }
    return "";
}

std::string checkJoints(const joint_state_t& m) {
    return node::allFinite(m.position_rad) && node::allFinite(m.velocity_rad_s) ? "" : "nan";
}

estimation::AttitudeEstimatorParams attitudeParams(const common::Config& c) {
    estimation::AttitudeEstimatorParams p;
    p.kp_per_s = c.getInRange("kp_per_s", p.kp_per_s, 0.0, 100.0);
    p.ti_s = c.getInRange("ti_s", p.ti_s, 1e-3, 1e12);
    p.kp_quick_per_s = c.getInRange("kp_quick_per_s", p.kp_quick_per_s, 0.0, 100.0);
    p.ti_quick_s = c.getInRange("ti_quick_s", p.ti_quick_s, 1e-3, 1e12);
    p.quick_learning_time_s = c.getInRange("quick_learning_time_s", p.quick_learning_time_s, 0.0, 60.0);
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string name = "state_estimator";
    return node::guardedMain(name, [&] {
        CLI::App app{"Stride state estimator"};
        node::ProcessArgs args;
        node::addProcessOptions(app, args);
        CLI11_PARSE(app, argc, argv);
        auto cfg = node::loadProcessSection(args, name);
        auto opts = node::nodeOptions(name, args, cfg);
        auto att_params = attitudeParams(cfg.optionalSection("attitude"));
        auto robot = node::loadRobotInfo(args.robot_dir);
        cfg.finish();
        node::saveResolvedConfig(args, name, cfg);

        node::Node n(opts);
        estimation::AttitudeEstimator attitude(att_params);
        int64_t last_imu_utime = -1;
        int64_t last_imu_seen = 0;
        n.subscribe<imu_t>(
            "IMU",
            [&](const imu_t& m) {
                const double dt = last_imu_utime < 0 ? 0.0 : 1e-6 * static_cast<double>(m.utime - last_imu_utime);
                last_imu_utime = m.utime;
                last_imu_seen = m.utime;
                attitude.update(dt, Eigen::Vector3d(m.gyro_rad_s[0], m.gyro_rad_s[1], m.gyro_rad_s[2]),
                                Eigen::Vector3d(m.accel_m_s2[0], m.accel_m_s2[1], m.accel_m_s2[2]));
            },
            checkImu);
        joint_state_t joints{};
        n.subscribe<joint_state_t>("JOINT_STATE", [&](const joint_state_t& m) { joints = m; }, checkJoints);

        est_state_t est{};
        n.run([&](int64_t now) {
            const Eigen::Quaterniond q = attitude.orientation();
            const auto fused = math::fusedFromQuat(q);
            est.utime = now;
            est.source_utime = last_imu_seen;
            est.quat_wxyz[0] = q.w();
            est.quat_wxyz[1] = q.x();
            est.quat_wxyz[2] = q.y();
            est.quat_wxyz[3] = q.z();
            est.fused_yaw_rad = fused.fused_yaw;
            est.fused_pitch_rad = fused.fused_pitch;
            est.fused_roll_rad = fused.fused_roll;
            est.fused_hemi = fused.hemi;
            for (int i = 0; i < 3; ++i) {
                est.angular_velocity_rad_s[i] = attitude.angularVelocity()[i];
                est.gyro_bias_rad_s[i] = attitude.gyroBias()[i];
            }
            est.estimator_converged = attitude.converged();
            n.publish("EST_STATE", est);
        });
        return 0;
    });
}
