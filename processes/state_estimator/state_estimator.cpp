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

#include "state_estimator.hpp"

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
#include <memory>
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

namespace stride::processes {

namespace {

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

// Everything the spec resolved: configuration, robot, model, stored calibration.
struct Settings {
    node::RobotInfo robot;
    std::shared_ptr<const model::RobotModel> model;
    Eigen::VectorXd halt;
    estimation::AttitudeEstimatorParams attitude;
    estimation::ComplementaryFilterParams baseline;
    bool publish_baseline = true;
    bool bias_enabled = true;
    double bias_apply_after_s = 1.0;
    estimation::GyroBiasAutoCalibrationParams bias;
    estimation::KinematicStateParams kinematics;
    estimation::KinematicAccelerationParams acceleration;
    bool compensate_only_walking = true;
    int64_t gait_state_timeout_us = 200000;
    bool stance_enabled = true;
    estimation::StanceFrameParams stance;
    std::string calib_path;
    Calibration calib;
};

class StateEstimator : public node::Process {
  public:
    StateEstimator(node::Node& n, Settings s)
        : node_(n),
          s_(std::move(s)),
          kinematic_acc_(s_.acceleration),
          kinematics_(*s_.model, s_.kinematics, s_.halt),
          stance_frame_(*s_.model, s_.stance),
          calib_(s_.calib),
          scale_model_(calib_.scale),
          offset_(calib_.imu_to_trunk),
          attitude_(s_.attitude),
          baseline_(s_.baseline),
          bias_cal_(s_.bias),
          q_(s_.halt),
          qd_(Eigen::VectorXd::Zero(s_.halt.size())) {
        if (calib_.have_bias) {
            attitude_.reset(Quaterniond::Identity(), initialBias());
            bias_cal_.reset(initialBias());
        }
        n.subscribe<imu_t>(
            "IMU", [this](const imu_t& m) { imu_queue_.push_back(m); }, checkImu);
        n.subscribe<joint_state_t>(
            "JOINT_STATE", [this](const joint_state_t& m) { joint_queue_.push_back(m); },
            checkJoints);
        n.subscribe<gait_state_t>("GAIT_STATE", [this](const gait_state_t& m) {
            if (m.walking) walking_seen_utime_ = m.utime;
        });
        n.subscribe<calib_cmd_t>(
            "CALIB_CMD", [this](const calib_cmd_t& m) { onCalibCmd(m); }, checkCalib);
    }

    void tick(int64_t now) override {
        for (const auto& m : imu_queue_) processImu(m);
        imu_queue_.clear();
        applyJointStates(now);
        const double dt = last_tick_ < 0 ? 0.0 : 1e-6 * static_cast<double>(now - last_tick_);
        last_tick_ = now;
        const Quaterniond qt = attitude_.orientation();
        const auto fused = math::fusedFromQuat(qt);
        est_.utime = now;
        est_.source_utime = last_imu_seen_;
        putQ(qt, est_.quat_wxyz);
        est_.fused_yaw_rad = fused.fused_yaw;
        est_.fused_pitch_rad = fused.fused_pitch;
        est_.fused_roll_rad = fused.fused_roll;
        est_.fused_hemi = fused.hemi;
        put3(attitude_.angularVelocity(), est_.angular_velocity_rad_s);
        // Reported in the IMU frame and raw gyro units, like the simulator's truth.
        put3(offset_.imuToTrunk().conjugate() * attitude_.gyroBias() / last_scale_,
             est_.gyro_bias_rad_s);
        if (have_joints_) {
            const auto& k = kinematics_.update(dt, q_, qt);
            // For the next tick's IMU samples (the joint state lags the IMU by a tick anyway).
            // Reference: the lower sole now, without the support hysteresis: a foot that has
            // begun to lift is no fixed point (in double support either foot is).
            kinematic_acc_.update(dt, k.sole_in_trunk_m,
                                  k.sole_left_m.z() <= k.sole_right_m.z() ? 0 : 1);
            put3(k.com_pos_m, est_.com_pos_m);
            put3(k.com_vel_m_s, est_.com_vel_m_s);
            put3(k.dcm_m, est_.dcm_m);
            est_.trunk_height_m = k.trunk_height_m;
            est_.support_foot = k.support_foot == estimation::Foot::kLeft ? 0 : 1;
            est_.contact_left = k.contact_left;
            est_.contact_right = k.contact_right;
            // Joint state: only once measured (no joints before the first JOINT_STATE).
            est_.num_joints = static_cast<int32_t>(s_.robot.joint_names.size());
            est_.joint_name = s_.robot.joint_names;
            est_.joint_pos_rad.assign(q_.data(), q_.data() + q_.size());
            est_.joint_vel_rad_s.assign(qd_.data(), qd_.data() + qd_.size());
            if (s_.stance_enabled) {
                estimation::StanceFrameInput si;
                si.q = q_;
                si.qd = qd_;
                si.odom_from_trunk = qt;
                si.stance = k.support_foot;
                const auto& sf = stance_frame_.update(si);
                put3(sf.stance_pos_odom_m, est_.stance_foot_pos_m);
                putQ(sf.stance_quat_odom, est_.stance_foot_quat_wxyz);
                put3(sf.base_pos_stance_m, est_.base_pos_stance_m);
                putQ(sf.base_quat_stance, est_.base_quat_stance_wxyz);
                put3(sf.base_vel_stance_m_s, est_.base_vel_stance_m_s);
                put3(sf.base_ang_vel_stance_rad_s, est_.base_ang_vel_stance_rad_s);
                est_.theta_rad = sf.theta_rad;
                est_.theta_rate_rad_s = sf.theta_rate_rad_s;
                est_.support_switches = sf.support_switches;
            }
        }
        est_.omega0_rad_s = kinematics_.omega0();
        est_.estimator_converged = attitude_.converged();
        est_.calibration_state = calib_running_;
        node_.publish("EST_STATE", est_);
        if (s_.publish_baseline) {
            const Quaterniond qb = baseline_.orientation();
            const auto fb = math::fusedFromQuat(qb);
            base_ = est_;
            putQ(qb, base_.quat_wxyz);
            base_.fused_yaw_rad = fb.fused_yaw;
            base_.fused_pitch_rad = fb.fused_pitch;
            base_.fused_roll_rad = fb.fused_roll;
            base_.fused_hemi = fb.hemi;
            put3(offset_.imuToTrunk().conjugate() * baseline_.gyroBias() / last_scale_,
                 base_.gyro_bias_rad_s);
            node_.publish("EST_STATE_BASELINE", base_);
        }
    }

  private:
    Vector3d initialBias() const {
        // Stored bias is IMU frame, raw units; the pipeline works on scaled trunk-frame rates.
        return Vector3d(offset_.toTrunk(scale_model_.scale(35.0) * calib_.gyro_bias_rad_s));
    }

    // Joint states are applied by their utime, not by arrival: a tick uses the newest one stamped
    // before it. servo_driver publishes the state of the same instant in answer to the same clock
    // tick, and whether it arrives before this tick runs is a race; by utime the live run and a
    // replay of its log take the same inputs.
    void applyJointStates(int64_t now) {
        std::stable_sort(
            joint_queue_.begin(), joint_queue_.end(),
            [](const joint_state_t& a, const joint_state_t& b) { return a.utime < b.utime; });
        std::size_t used = 0;
        for (; used < joint_queue_.size() && joint_queue_[used].utime < now; ++used) {
            const auto& m = joint_queue_[used];
            const auto idx = node::mapJoints(s_.robot, m.name);
            for (std::size_t k = 0; k < idx.size(); ++k) {
                if (idx[k] < 0) continue;
                q_[idx[k]] = m.position_rad[k];
                qd_[idx[k]] = m.velocity_rad_s[k];
            }
            have_joints_ = true;
        }
        joint_queue_.erase(joint_queue_.begin(),
                           joint_queue_.begin() + static_cast<std::ptrdiff_t>(used));
    }

    bool compensating(int64_t now) const {
        if (!s_.acceleration.enabled) return false;
        if (!s_.compensate_only_walking) return true;
        return walking_seen_utime_ >= 0 && now - walking_seen_utime_ <= s_.gait_state_timeout_us;
    }

    void onCalibCmd(const calib_cmd_t& m) {
        try {
            switch (m.kind) {
                case calib_cmd_t::GYRO_SCALE_LOW:
                case calib_cmd_t::GYRO_SCALE_HIGH:
                    scale_cal_.start(std::abs(m.reference_angle_rad), m.duration_s);
                    break;
                case calib_cmd_t::ORIENTATION_OFFSET:
                    offset_cal_.start(m.duration_s);
                    break;
                case calib_cmd_t::GYRO_BIAS:
                    bias_cal_.forget();
                    bias_calib_left_s_ = m.duration_s;
                    break;
            }
            calib_running_ = m.kind;
            std::fprintf(stderr, "state_estimator: calibration %d started (%.1f s)\n", m.kind,
                         m.duration_s);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "state_estimator: CALIB_CMD refused: %s\n", e.what());
            node_.reject("CALIB_CMD", "refused");
        }
    }

    // Re-expresses the filters' state when the IMU -> trunk offset changes.
    void changeOffset(const Quaterniond& new_offset) {
        const Quaterniond old = offset_.imuToTrunk();
        const Quaterniond rel = new_offset * old.conjugate();  // old trunk -> new trunk coordinates
        attitude_.reset((attitude_.orientation() * rel.conjugate()).normalized(),
                        rel * attitude_.gyroBias(), false);
        baseline_.reset((baseline_.orientation() * rel.conjugate()).normalized(),
                        baseline_.gyroBias());
        bias_cal_.reset(rel * bias_cal_.state().bias_rad_s);
        offset_ = estimation::ImuMountingOffset(new_offset);
    }

    void processImu(const imu_t& m) {
        const double dt =
            last_imu_utime_ < 0 ? 0.0 : 1e-6 * static_cast<double>(m.utime - last_imu_utime_);
        last_imu_utime_ = m.utime;
        last_imu_seen_ = m.utime;
        const Vector3d raw_gyro = v3(m.gyro_rad_s), raw_acc = v3(m.accel_m_s2);
        const double s = scale_model_.scale(m.temperature_c);
        last_scale_ = s;
        const Vector3d gyro = offset_.toTrunk(s * raw_gyro);
        const Vector3d acc = offset_.toTrunk(raw_acc);
        if (s_.bias_enabled) {
            const auto& b = bias_cal_.update(dt, gyro, acc);
            if (b.resting && b.averaged_time_s >= s_.bias_apply_after_s)
                attitude_.setGyroBias(b.bias_rad_s);
        }
        kinematic_acc_.propagate(dt, gyro - attitude_.gyroBias());
        attitude_.update(dt, gyro, compensating(m.utime) ? kinematic_acc_.compensate(acc) : acc);
        baseline_.update(dt, gyro, acc);
        if (scale_cal_.active()) {
            if (auto r = scale_cal_.addSample(dt, attitude_.orientation(), s, m.temperature_c)) {
                const bool low = calib_running_ == calib_cmd_t::GYRO_SCALE_LOW;
                calib_running_ = 0;
                if (!r->valid) {
                    std::fprintf(stderr, "state_estimator: gyro scale calibration failed: %s\n",
                                 r->message.c_str());
                } else {
                    auto p = calib_.scale;
                    (low ? p.low_temperature_c : p.high_temperature_c) = r->temperature_c;
                    (low ? p.low_scale : p.high_scale) = r->scale;
                    try {
                        estimation::validate(p);
                        calib_.scale = p;
                        scale_model_ = estimation::GyroScaleModel(p);
                        char note[200];
                        std::snprintf(note, sizeof note,
                                      "gyro scale %s: %.6f at %.2f C (measured %.4f rad, "
                                      "reference %.4f rad)",
                                      low ? "low" : "high", r->scale, r->temperature_c,
                                      r->measured_angle_rad, r->reference_angle_rad);
                        saveCalibration(s_.calib_path, calib_, note);
                    } catch (const std::exception& e) {
                        std::fprintf(stderr, "state_estimator: gyro scale result not used: %s\n",
                                     e.what());
                    }
                }
            }
        }
        if (offset_cal_.active()) {
            if (auto r = offset_cal_.addSample(dt, raw_gyro, raw_acc)) {
                calib_running_ = 0;
                if (!r->valid) {
                    std::fprintf(stderr,
                                 "state_estimator: orientation offset calibration failed: %s\n",
                                 r->message.c_str());
                } else {
                    changeOffset(r->imu_to_trunk);
                    calib_.imu_to_trunk = r->imu_to_trunk;
                    calib_.have_offset = true;
                    char note[200];
                    std::snprintf(note, sizeof note,
                                  "orientation offset: pitch %.5f rad, roll %.5f rad",
                                  r->offset_pitch_rad, r->offset_roll_rad);
                    saveCalibration(s_.calib_path, calib_, note);
                }
            }
        }
        if (bias_calib_left_s_ > 0 && dt > 0) {
            bias_calib_left_s_ -= dt;
            if (bias_calib_left_s_ <= 0) {
                calib_running_ = 0;
                const auto& b = bias_cal_.state();
                if (b.averaged_time_s <= 0) {
                    std::fprintf(stderr,
                                 "state_estimator: gyro bias calibration failed: no rest detected; "
                                 "keep the robot still and retry\n");
                } else {
                    calib_.gyro_bias_rad_s = offset_.imuToTrunk().conjugate() * b.bias_rad_s / s;
                    calib_.have_bias = true;
                    char note[200];
                    std::snprintf(note, sizeof note, "gyro bias from %.2f s of rest",
                                  b.averaged_time_s);
                    saveCalibration(s_.calib_path, calib_, note);
                }
            }
        }
    }

    node::Node& node_;
    const Settings s_;
    estimation::KinematicAcceleration kinematic_acc_;
    estimation::KinematicState kinematics_;
    estimation::StanceFrame stance_frame_;
    Calibration calib_;
    estimation::GyroScaleModel scale_model_;
    estimation::ImuMountingOffset offset_;
    estimation::AttitudeEstimator attitude_;
    estimation::ComplementaryFilter baseline_;
    estimation::GyroBiasAutoCalibrator bias_cal_;
    estimation::GyroScaleCalibrator scale_cal_;
    estimation::ImuOffsetCalibrator offset_cal_;
    int8_t calib_running_ = 0;
    double bias_calib_left_s_ = 0.0;

    std::vector<imu_t> imu_queue_;
    std::vector<joint_state_t> joint_queue_;
    Eigen::VectorXd q_;
    Eigen::VectorXd qd_;
    bool have_joints_ = false;
    int64_t walking_seen_utime_ = -1;  // newest GAIT_STATE reporting walking

    int64_t last_imu_utime_ = -1;
    int64_t last_imu_seen_ = 0;
    double last_scale_ = 1.0;
    int64_t last_tick_ = -1;
    est_state_t est_{};
    est_state_t base_{};
};

}  // namespace

node::ProcessSpec stateEstimatorSpec(const node::ProcessArgs& args) {
    const std::string name = "state_estimator";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    Settings s;
    s.attitude = attitudeParams(cfg.optionalSection("attitude"));
    s.publish_baseline = cfg.get<bool>("publish_baseline", true);
    s.baseline.time_constant_s =
        cfg.optionalSection("baseline")
            .getInRange("time_constant_s", s.baseline.time_constant_s, 1e-3, 100.0);
    const auto bc = cfg.optionalSection("bias_calibration");
    s.bias_enabled = bc.get<bool>("enabled", true);
    s.bias_apply_after_s = bc.getInRange("apply_after_averaged_s", 1.0, 0.0, 1e6);
    auto& bias = s.bias;
    bias.nominal_rate_hz = bc.getInRange("nominal_rate_hz", 1000.0, 1.0, 1e5);
    bias.window_s = bc.getInRange("window_s", bias.window_s, 0.01, 60.0);
    bias.max_gyro_std_rad_s =
        bc.getInRange("max_gyro_std_rad_s", bias.max_gyro_std_rad_s, 0.0, 10.0);
    bias.max_acc_std_m_s2 = bc.getInRange("max_acc_std_m_s2", bias.max_acc_std_m_s2, 0.0, 10.0);
    bias.min_rest_duration_s =
        bc.getInRange("min_rest_duration_s", bias.min_rest_duration_s, 0.0, 60.0);
    const auto kc = cfg.optionalSection("kinematics");
    auto& kin = s.kinematics;
    kin.com_height_m = kc.getInRange("com_height_m", 0.0, 0.0, 5.0);
    kin.support_hysteresis_m =
        kc.getInRange("support_hysteresis_m", kin.support_hysteresis_m, 0.0, 0.2);
    kin.contact_height_m = kc.getInRange("contact_height_m", kin.contact_height_m, 0.0, 0.2);
    kin.velocity_time_constant_s =
        kc.getInRange("velocity_time_constant_s", kin.velocity_time_constant_s, 0.0, 10.0);
    const auto ac = cfg.optionalSection("acceleration_compensation");
    auto& acc = s.acceleration;
    acc.enabled = ac.get<bool>("enabled", acc.enabled);
    acc.cutoff_hz = ac.getInRange("cutoff_hz", acc.cutoff_hz, 0.1, 100.0);
    acc.damping = ac.getInRange("damping", acc.damping, 0.1, 5.0);
    acc.max_accel_m_s2 = ac.getInRange("max_accel_m_s2", acc.max_accel_m_s2, 0.0, 50.0);
    s.compensate_only_walking = ac.get<bool>("only_while_walking", true);
    s.gait_state_timeout_us =
        static_cast<int64_t>(1e6 * ac.getInRange("gait_state_timeout_s", 0.2, 0.001, 10.0));
    s.stance_enabled = cfg.optionalSection("stance_frame").get<bool>("enabled", true);
    s.calib_path = cfg.get<std::string>("calibration_file", "");
    s.robot = node::loadRobotInfo(args.robot_dir);
    if (s.calib_path.empty()) s.calib_path = s.robot.dir + "/calibration.yaml";
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);

    // Robot: nominal IMU mounting (robot.yaml imu.rpy_rad: IMU axes relative to the trunk) and
    // the sole offset; the model for the kinematics.
    const auto robot_yaml = common::Config::loadFile(s.robot.dir + "/robot.yaml");
    const Quaterniond nominal_offset =
        rpyQuat(robot_yaml.optionalSection("imu").getVector("rpy_rad", 3, {0, 0, 0}));
    {
        const auto p = robot_yaml.optionalSection("imu").getVector("position_m", 3, {0, 0, 0});
        acc.imu_position_m = Vector3d(p[0], p[1], p[2]);
    }
    kin.sole_below_ankle_m =
        robot_yaml.section("robot").getInRange("sole_below_ankle_m", 0.039, 0.0, 1.0);
    s.model = std::make_shared<const model::RobotModel>(
        model::RobotModel::fromUrdfFile(s.robot.urdf_path, s.robot.joint_names));
    s.halt = Eigen::Map<const Eigen::VectorXd>(
        s.robot.halt_positions_rad.data(),
        static_cast<Eigen::Index>(s.robot.halt_positions_rad.size()));
    s.stance.trunk_link = robot_yaml.section("robot").get<std::string>("trunk_link", "trunk");
    s.stance.sole_below_ankle_m = kin.sole_below_ankle_m;
    s.calib = loadCalibration(s.calib_path, nominal_offset);
    return {opts, [s](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<StateEstimator>(n, s);
            }};
}

}  // namespace stride::processes
