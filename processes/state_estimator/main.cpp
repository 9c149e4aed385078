// state_estimator: IMU + JOINT_STATE + CALIB_CMD -> EST_STATE (and EST_STATE_BASELINE).
//
// Pipeline per IMU sample (dt from the samples' time stamps), fused-angle paper §IV:
//   raw gyro -> gyro scale s(T) (saturated linear interpolation, calibrated) -> IMU -> trunk
//   mounting offset (robot.yaml nominal, or the calibration) -> gyro bias auto-calibration (rest
//   detection; its bias is handed to the estimator once enough rest was averaged) -> attitude
//   estimator, whose accelerometer reading has the IMU's kinematic linear acceleration (leg
//   kinematics, support foot fixed; KinematicAcceleration) removed while GAIT_STATE reports
//   walking (a robot held in the air has no fixed foot). The plain complementary filter runs on
//   the same, uncompensated samples as the baseline.
// Each tick (loop rate): the kinematic state (CoM, DCM, support foot) from the newest joint state
// and the estimated orientation, then EST_STATE. IMU samples are queued by the handler and
// processed in the tick so the compute time in PROC_STATUS covers the whole pipeline, and so a
// replay (same messages in the same order) reproduces the output exactly.
// CALIB_CMD starts a calibration; its result is written to the calibration file (default
// <robot>/calibration.yaml), which is read at start-up.

#include <stride/calib_cmd_t.hpp>
#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_state_t.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "stride/estimation/attitude_estimator.hpp"
#include "stride/estimation/complementary_filter.hpp"
#include "stride/estimation/gyro_bias_calibration.hpp"
#include "stride/estimation/gyro_scale_calibration.hpp"
#include "stride/estimation/imu_offset_calibration.hpp"
#include "stride/estimation/kinematic_acceleration.hpp"
#include "stride/estimation/kinematic_state.hpp"
#include "stride/estimation/stance_frame.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/model/robot_model.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"

namespace {

using namespace stride;
using Eigen::Quaterniond;
using Eigen::Vector3d;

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
    if (m.num_joints < 0 || static_cast<std::size_t>(m.num_joints) != m.name.size()) return "size";
    return node::allFinite(m.position_rad) && node::allFinite(m.velocity_rad_s) ? "" : "nan";
}

std::string checkCalib(const calib_cmd_t& m) {
    if (m.kind < calib_cmd_t::GYRO_SCALE_LOW || m.kind > calib_cmd_t::GYRO_BIAS) return "kind";
    if (!std::isfinite(m.duration_s) || m.duration_s <= 0 || m.duration_s > 600) return "range";
    if (!std::isfinite(m.reference_angle_rad)) return "nan";
    return "";
}

estimation::AttitudeEstimatorParams attitudeParams(const common::Config& c) {
    estimation::AttitudeEstimatorParams p;
    p.kp_per_s = c.getInRange("kp_per_s", p.kp_per_s, 0.0, 100.0);
    p.ti_s = c.getInRange("ti_s", p.ti_s, 1e-3, 1e12);
    p.kp_quick_per_s = c.getInRange("kp_quick_per_s", p.kp_quick_per_s, 0.0, 100.0);
    p.ti_quick_s = c.getInRange("ti_quick_s", p.ti_quick_s, 1e-3, 1e12);
    p.quick_learning_time_s =
        c.getInRange("quick_learning_time_s", p.quick_learning_time_s, 0.0, 60.0);
    p.acc_trust_band_m_s2 = c.getInRange("acc_trust_band_m_s2", p.acc_trust_band_m_s2, 0.0, 100.0);
    return p;
}

Vector3d v3(const double* p) {
    return Vector3d(p[0], p[1], p[2]);
}
void put3(const Vector3d& v, double* out) {
    for (int i = 0; i < 3; ++i) out[i] = v[i];
}
void putQ(const Quaterniond& q, double* out) {
    out[0] = q.w();
    out[1] = q.x();
    out[2] = q.y();
    out[3] = q.z();
}

Quaterniond rpyQuat(const std::vector<double>& rpy) {
    return Quaterniond(Eigen::AngleAxisd(rpy[2], Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy[1], Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy[0], Vector3d::UnitX()));
}

// Calibration results kept in the robot's calibration file.
struct Calibration {
    estimation::GyroScaleModelParams scale;
    Quaterniond imu_to_trunk = Quaterniond::Identity();
    bool have_offset = false;
    Vector3d gyro_bias_rad_s = Vector3d::Zero();  // IMU frame, raw gyro units
    bool have_bias = false;
};

Calibration loadCalibration(const std::string& path, const Quaterniond& nominal_offset) {
    Calibration c;
    c.imu_to_trunk = nominal_offset;
    if (!std::filesystem::exists(path)) {
        std::fprintf(stderr, "state_estimator: no calibration file %s: nominal IMU model\n",
                     path.c_str());
        return c;
    }
    auto f = common::Config::loadFile(path);
    auto s = f.optionalSection("gyro_scale");
    c.scale.low_temperature_c =
        s.getInRange("low_temperature_c", c.scale.low_temperature_c, -60, 150);
    c.scale.low_scale = s.getInRange("low_scale", c.scale.low_scale, 0.5, 1.5);
    c.scale.high_temperature_c =
        s.getInRange("high_temperature_c", c.scale.high_temperature_c, -60, 150);
    c.scale.high_scale = s.getInRange("high_scale", c.scale.high_scale, 0.5, 1.5);
    estimation::validate(c.scale);
    if (f.has("imu_to_trunk_wxyz")) {
        const auto q = f.getVector("imu_to_trunk_wxyz", 4, {});
        c.imu_to_trunk = Quaterniond(q[0], q[1], q[2], q[3]).normalized();
        c.have_offset = true;
    }
    if (f.has("gyro_bias_rad_s")) {
        const auto b = f.getVector("gyro_bias_rad_s", 3, {});
        c.gyro_bias_rad_s = Vector3d(b[0], b[1], b[2]);
        c.have_bias = true;
    }
    f.optionalSection("info").get<std::string>("last", "");  // free text, for people
    f.finish();
    std::fprintf(stderr, "state_estimator: calibration from %s\n", path.c_str());
    return c;
}

void saveCalibration(const std::string& path, const Calibration& c, const std::string& note) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp);
        if (!o) throw std::runtime_error("cannot write the calibration file " + tmp);
        char buf[512];
        o << "# IMU calibration of this robot, written by state_estimator (CALIB_CMD) and read at\n"
             "# its start-up. Delete it to return to the nominal IMU model of robot.yaml.\n";
        std::snprintf(
            buf, sizeof buf,
            "gyro_scale:                # true rate = scale(T) * raw, saturated linear in T\n"
            "  low_temperature_c: %.17g\n  low_scale: %.17g\n"
            "  high_temperature_c: %.17g\n  high_scale: %.17g\n",
            c.scale.low_temperature_c, c.scale.low_scale, c.scale.high_temperature_c,
            c.scale.high_scale);
        o << buf;
        if (c.have_offset) {
            const auto& q = c.imu_to_trunk;
            std::snprintf(buf, sizeof buf,
                          "imu_to_trunk_wxyz: [%.17g, %.17g, %.17g, %.17g]   # v_trunk = q v_imu\n",
                          q.w(), q.x(), q.y(), q.z());
            o << buf;
        }
        if (c.have_bias) {
            std::snprintf(buf, sizeof buf,
                          "gyro_bias_rad_s: [%.17g, %.17g, %.17g]   # IMU frame, raw\n",
                          c.gyro_bias_rad_s[0], c.gyro_bias_rad_s[1], c.gyro_bias_rad_s[2]);
            o << buf;
        }
        o << "info:\n  last: \"" << note << "\"\n";
    }
    std::filesystem::rename(tmp, path);
    std::fprintf(stderr, "state_estimator: %s -> %s\n", note.c_str(), path.c_str());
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
        estimation::ComplementaryFilterParams base_params;
        const bool publish_baseline = cfg.get<bool>("publish_baseline", true);
        base_params.time_constant_s =
            cfg.optionalSection("baseline")
                .getInRange("time_constant_s", base_params.time_constant_s, 1e-3, 100.0);
        const auto bc = cfg.optionalSection("bias_calibration");
        const bool bias_enabled = bc.get<bool>("enabled", true);
        const double bias_apply_after_s = bc.getInRange("apply_after_averaged_s", 1.0, 0.0, 1e6);
        estimation::GyroBiasAutoCalibrationParams bias_params;
        bias_params.nominal_rate_hz = bc.getInRange("nominal_rate_hz", 1000.0, 1.0, 1e5);
        bias_params.window_s = bc.getInRange("window_s", bias_params.window_s, 0.01, 60.0);
        bias_params.max_gyro_std_rad_s =
            bc.getInRange("max_gyro_std_rad_s", bias_params.max_gyro_std_rad_s, 0.0, 10.0);
        bias_params.max_acc_std_m_s2 =
            bc.getInRange("max_acc_std_m_s2", bias_params.max_acc_std_m_s2, 0.0, 10.0);
        bias_params.min_rest_duration_s =
            bc.getInRange("min_rest_duration_s", bias_params.min_rest_duration_s, 0.0, 60.0);
        const auto kc = cfg.optionalSection("kinematics");
        estimation::KinematicStateParams kin_params;
        kin_params.com_height_m = kc.getInRange("com_height_m", 0.0, 0.0, 5.0);
        kin_params.support_hysteresis_m =
            kc.getInRange("support_hysteresis_m", kin_params.support_hysteresis_m, 0.0, 0.2);
        kin_params.contact_height_m =
            kc.getInRange("contact_height_m", kin_params.contact_height_m, 0.0, 0.2);
        kin_params.velocity_time_constant_s = kc.getInRange(
            "velocity_time_constant_s", kin_params.velocity_time_constant_s, 0.0, 10.0);
        const auto ac = cfg.optionalSection("acceleration_compensation");
        estimation::KinematicAccelerationParams acc_params;
        acc_params.enabled = ac.get<bool>("enabled", acc_params.enabled);
        acc_params.cutoff_hz = ac.getInRange("cutoff_hz", acc_params.cutoff_hz, 0.1, 100.0);
        acc_params.damping = ac.getInRange("damping", acc_params.damping, 0.1, 5.0);
        acc_params.max_accel_m_s2 =
            ac.getInRange("max_accel_m_s2", acc_params.max_accel_m_s2, 0.0, 50.0);
        const bool compensate_only_walking = ac.get<bool>("only_while_walking", true);
        const int64_t gait_state_timeout_us =
            static_cast<int64_t>(1e6 * ac.getInRange("gait_state_timeout_s", 0.2, 0.001, 10.0));
        const bool stance_enabled = cfg.optionalSection("stance_frame").get<bool>("enabled", true);
        std::string calib_path = cfg.get<std::string>("calibration_file", "");
        auto robot = node::loadRobotInfo(args.robot_dir);
        if (calib_path.empty()) calib_path = robot.dir + "/calibration.yaml";
        cfg.finish();
        node::saveResolvedConfig(args, name, cfg);

        // Robot: nominal IMU mounting (robot.yaml imu.rpy_rad: IMU axes relative to the trunk) and
        // the sole offset; the model for the kinematics.
        const auto robot_yaml = common::Config::loadFile(robot.dir + "/robot.yaml");
        const Quaterniond nominal_offset =
            rpyQuat(robot_yaml.optionalSection("imu").getVector("rpy_rad", 3, {0, 0, 0}));
        {
            const auto p = robot_yaml.optionalSection("imu").getVector("position_m", 3, {0, 0, 0});
            acc_params.imu_position_m = Vector3d(p[0], p[1], p[2]);
        }
        estimation::KinematicAcceleration kinematic_acc(acc_params);
        kin_params.sole_below_ankle_m =
            robot_yaml.section("robot").getInRange("sole_below_ankle_m", 0.039, 0.0, 1.0);
        const auto model = model::RobotModel::fromUrdfFile(robot.urdf_path, robot.joint_names);
        const Eigen::VectorXd halt = Eigen::Map<const Eigen::VectorXd>(
            robot.halt_positions_rad.data(),
            static_cast<Eigen::Index>(robot.halt_positions_rad.size()));
        estimation::KinematicState kinematics(model, kin_params, halt);
        estimation::StanceFrameParams stance_params;
        stance_params.trunk_link =
            robot_yaml.section("robot").get<std::string>("trunk_link", "trunk");
        stance_params.sole_below_ankle_m = kin_params.sole_below_ankle_m;
        estimation::StanceFrame stance_frame(model, stance_params);

        Calibration calib = loadCalibration(calib_path, nominal_offset);
        estimation::GyroScaleModel scale_model(calib.scale);
        estimation::ImuMountingOffset offset(calib.imu_to_trunk);

        estimation::AttitudeEstimator attitude(att_params);
        estimation::ComplementaryFilter baseline(base_params);
        estimation::GyroBiasAutoCalibrator bias_cal(bias_params);
        auto initialBias = [&] {
            // Stored bias is IMU frame, raw units; the pipeline works on scaled trunk-frame rates.
            return Vector3d(offset.toTrunk(scale_model.scale(35.0) * calib.gyro_bias_rad_s));
        };
        if (calib.have_bias) {
            attitude.reset(Quaterniond::Identity(), initialBias());
            bias_cal.reset(initialBias());
        }
        estimation::GyroScaleCalibrator scale_cal;
        estimation::ImuOffsetCalibrator offset_cal;
        int8_t calib_running = 0;
        double bias_calib_left_s = 0.0;

        node::Node n(opts);
        std::vector<imu_t> imu_queue;
        n.subscribe<imu_t>(
            "IMU", [&](const imu_t& m) { imu_queue.push_back(m); }, checkImu);
        Eigen::VectorXd q = halt;
        Eigen::VectorXd qd = Eigen::VectorXd::Zero(halt.size());
        bool have_joints = false;
        // Joint states are applied by their utime, not by arrival: a tick uses the newest one
        // stamped before it. servo_driver publishes the state of the same instant in answer to
        // the same clock tick, and whether it arrives before this tick runs is a race; by
        // utime the live run and a replay of its log take the same inputs.
        std::vector<joint_state_t> joint_queue;
        n.subscribe<joint_state_t>(
            "JOINT_STATE", [&](const joint_state_t& m) { joint_queue.push_back(m); }, checkJoints);
        auto applyJointStates = [&](int64_t now) {
            std::stable_sort(
                joint_queue.begin(), joint_queue.end(),
                [](const joint_state_t& a, const joint_state_t& b) { return a.utime < b.utime; });
            std::size_t used = 0;
            for (; used < joint_queue.size() && joint_queue[used].utime < now; ++used) {
                const auto& m = joint_queue[used];
                const auto idx = node::mapJoints(robot, m.name);
                for (std::size_t k = 0; k < idx.size(); ++k) {
                    if (idx[k] < 0) continue;
                    q[idx[k]] = m.position_rad[k];
                    qd[idx[k]] = m.velocity_rad_s[k];
                }
                have_joints = true;
            }
            joint_queue.erase(joint_queue.begin(),
                              joint_queue.begin() + static_cast<std::ptrdiff_t>(used));
        };
        int64_t walking_seen_utime = -1;  // newest GAIT_STATE reporting walking
        n.subscribe<gait_state_t>("GAIT_STATE", [&](const gait_state_t& m) {
            if (m.walking) walking_seen_utime = m.utime;
        });
        auto compensating = [&](int64_t now) {
            if (!acc_params.enabled) return false;
            if (!compensate_only_walking) return true;
            return walking_seen_utime >= 0 && now - walking_seen_utime <= gait_state_timeout_us;
        };
        n.subscribe<calib_cmd_t>(
            "CALIB_CMD",
            [&](const calib_cmd_t& m) {
                try {
                    switch (m.kind) {
                        case calib_cmd_t::GYRO_SCALE_LOW:
                        case calib_cmd_t::GYRO_SCALE_HIGH:
                            scale_cal.start(std::abs(m.reference_angle_rad), m.duration_s);
                            break;
                        case calib_cmd_t::ORIENTATION_OFFSET:
                            offset_cal.start(m.duration_s);
                            break;
                        case calib_cmd_t::GYRO_BIAS:
                            bias_cal.forget();
                            bias_calib_left_s = m.duration_s;
                            break;
                    }
                    calib_running = m.kind;
                    std::fprintf(stderr, "state_estimator: calibration %d started (%.1f s)\n",
                                 m.kind, m.duration_s);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "state_estimator: CALIB_CMD refused: %s\n", e.what());
                    n.reject("CALIB_CMD", "refused");
                }
            },
            checkCalib);

        // Re-expresses the filters' state when the IMU -> trunk offset changes.
        auto changeOffset = [&](const Quaterniond& new_offset) {
            const Quaterniond old = offset.imuToTrunk();
            const Quaterniond rel =
                new_offset * old.conjugate();  // old trunk -> new trunk coordinates
            attitude.reset((attitude.orientation() * rel.conjugate()).normalized(),
                           rel * attitude.gyroBias(), false);
            baseline.reset((baseline.orientation() * rel.conjugate()).normalized(),
                           baseline.gyroBias());
            bias_cal.reset(rel * bias_cal.state().bias_rad_s);
            offset = estimation::ImuMountingOffset(new_offset);
        };

        int64_t last_imu_utime = -1;
        int64_t last_imu_seen = 0;
        double last_scale = 1.0;
        auto processImu = [&](const imu_t& m) {
            const double dt =
                last_imu_utime < 0 ? 0.0 : 1e-6 * static_cast<double>(m.utime - last_imu_utime);
            last_imu_utime = m.utime;
            last_imu_seen = m.utime;
            const Vector3d raw_gyro = v3(m.gyro_rad_s), raw_acc = v3(m.accel_m_s2);
            const double s = scale_model.scale(m.temperature_c);
            last_scale = s;
            const Vector3d gyro = offset.toTrunk(s * raw_gyro);
            const Vector3d acc = offset.toTrunk(raw_acc);
            if (bias_enabled) {
                const auto& b = bias_cal.update(dt, gyro, acc);
                if (b.resting && b.averaged_time_s >= bias_apply_after_s)
                    attitude.setGyroBias(b.bias_rad_s);
            }
            kinematic_acc.propagate(dt, gyro - attitude.gyroBias());
            attitude.update(dt, gyro, compensating(m.utime) ? kinematic_acc.compensate(acc) : acc);
            baseline.update(dt, gyro, acc);
            if (scale_cal.active()) {
                if (auto r = scale_cal.addSample(dt, attitude.orientation(), s, m.temperature_c)) {
                    const bool low = calib_running == calib_cmd_t::GYRO_SCALE_LOW;
                    calib_running = 0;
                    if (!r->valid) {
                        std::fprintf(stderr, "state_estimator: gyro scale calibration failed: %s\n",
                                     r->message.c_str());
                    } else {
                        auto p = calib.scale;
                        (low ? p.low_temperature_c : p.high_temperature_c) = r->temperature_c;
                        (low ? p.low_scale : p.high_scale) = r->scale;
                        try {
                            estimation::validate(p);
                            calib.scale = p;
                            scale_model = estimation::GyroScaleModel(p);
                            char note[200];
                            std::snprintf(note, sizeof note,
                                          "gyro scale %s: %.6f at %.2f C (measured %.4f rad, "
                                          "reference %.4f rad)",
                                          low ? "low" : "high", r->scale, r->temperature_c,
                                          r->measured_angle_rad, r->reference_angle_rad);
                            saveCalibration(calib_path, calib, note);
                        } catch (const std::exception& e) {
                            std::fprintf(stderr,
                                         "state_estimator: gyro scale result not used: %s\n",
                                         e.what());
                        }
                    }
                }
            }
            if (offset_cal.active()) {
                if (auto r = offset_cal.addSample(dt, raw_gyro, raw_acc)) {
                    calib_running = 0;
                    if (!r->valid) {
                        std::fprintf(stderr,
                                     "state_estimator: orientation offset calibration failed: %s\n",
                                     r->message.c_str());
                    } else {
                        changeOffset(r->imu_to_trunk);
                        calib.imu_to_trunk = r->imu_to_trunk;
                        calib.have_offset = true;
                        char note[200];
                        std::snprintf(note, sizeof note,
                                      "orientation offset: pitch %.5f rad, roll %.5f rad",
                                      r->offset_pitch_rad, r->offset_roll_rad);
                        saveCalibration(calib_path, calib, note);
                    }
                }
            }
            if (bias_calib_left_s > 0 && dt > 0) {
                bias_calib_left_s -= dt;
                if (bias_calib_left_s <= 0) {
                    calib_running = 0;
                    const auto& b = bias_cal.state();
                    if (b.averaged_time_s <= 0) {
                        std::fprintf(
                            stderr,
                            "state_estimator: gyro bias calibration failed: no rest detected; "
                            "keep the robot still and retry\n");
                    } else {
                        calib.gyro_bias_rad_s = offset.imuToTrunk().conjugate() * b.bias_rad_s / s;
                        calib.have_bias = true;
                        char note[200];
                        std::snprintf(note, sizeof note, "gyro bias from %.2f s of rest",
                                      b.averaged_time_s);
                        saveCalibration(calib_path, calib, note);
                    }
                }
            }
        };

        est_state_t est{};
        est_state_t base{};
        int64_t last_tick = -1;
        n.run([&](int64_t now) {
            for (const auto& m : imu_queue) processImu(m);
            imu_queue.clear();
            applyJointStates(now);
            const double dt = last_tick < 0 ? 0.0 : 1e-6 * static_cast<double>(now - last_tick);
            last_tick = now;
            const Quaterniond qt = attitude.orientation();
            const auto fused = math::fusedFromQuat(qt);
            est.utime = now;
            est.source_utime = last_imu_seen;
            putQ(qt, est.quat_wxyz);
            est.fused_yaw_rad = fused.fused_yaw;
            est.fused_pitch_rad = fused.fused_pitch;
            est.fused_roll_rad = fused.fused_roll;
            est.fused_hemi = fused.hemi;
            put3(attitude.angularVelocity(), est.angular_velocity_rad_s);
            // Reported in the IMU frame and raw gyro units, like the simulator's truth.
            put3(offset.imuToTrunk().conjugate() * attitude.gyroBias() / last_scale,
                 est.gyro_bias_rad_s);
            if (have_joints) {
                const auto& k = kinematics.update(dt, q, qt);
                // For the next tick's IMU samples (the joint state lags the IMU by a tick anyway).
                // Reference: the lower sole now, without the support hysteresis: a foot that has
                // begun to lift is no fixed point (in double support either foot is).
                kinematic_acc.update(dt, k.sole_in_trunk_m,
                                     k.sole_left_m.z() <= k.sole_right_m.z() ? 0 : 1);
                put3(k.com_pos_m, est.com_pos_m);
                put3(k.com_vel_m_s, est.com_vel_m_s);
                put3(k.dcm_m, est.dcm_m);
                est.trunk_height_m = k.trunk_height_m;
                est.support_foot = k.support_foot == estimation::Foot::kLeft ? 0 : 1;
                est.contact_left = k.contact_left;
                est.contact_right = k.contact_right;
                // Joint state: only once measured (no joints before the first JOINT_STATE).
                est.num_joints = static_cast<int32_t>(robot.joint_names.size());
                est.joint_name = robot.joint_names;
                est.joint_pos_rad.assign(q.data(), q.data() + q.size());
                est.joint_vel_rad_s.assign(qd.data(), qd.data() + qd.size());
                if (stance_enabled) {
                    estimation::StanceFrameInput si;
                    si.q = q;
                    si.qd = qd;
                    si.odom_from_trunk = qt;
                    si.stance = k.support_foot;
                    const auto& s = stance_frame.update(si);
                    put3(s.stance_pos_odom_m, est.stance_foot_pos_m);
                    putQ(s.stance_quat_odom, est.stance_foot_quat_wxyz);
                    put3(s.base_pos_stance_m, est.base_pos_stance_m);
                    putQ(s.base_quat_stance, est.base_quat_stance_wxyz);
                    put3(s.base_vel_stance_m_s, est.base_vel_stance_m_s);
                    put3(s.base_ang_vel_stance_rad_s, est.base_ang_vel_stance_rad_s);
                    est.theta_rad = s.theta_rad;
                    est.theta_rate_rad_s = s.theta_rate_rad_s;
                    est.support_switches = s.support_switches;
                }
            }
            est.omega0_rad_s = kinematics.omega0();
            est.estimator_converged = attitude.converged();
            est.calibration_state = calib_running;
            n.publish("EST_STATE", est);
            if (publish_baseline) {
                const Quaterniond qb = baseline.orientation();
                const auto fb = math::fusedFromQuat(qb);
                base = est;
                putQ(qb, base.quat_wxyz);
                base.fused_yaw_rad = fb.fused_yaw;
                base.fused_pitch_rad = fb.fused_pitch;
                base.fused_roll_rad = fb.fused_roll;
                base.fused_hemi = fb.hemi;
                put3(offset.imuToTrunk().conjugate() * baseline.gyroBias() / last_scale,
                     base.gyro_bias_rad_s);
                n.publish("EST_STATE_BASELINE", base);
            }
        });
        return 0;
    });
}
