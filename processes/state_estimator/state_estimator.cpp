// state_estimator: IMU + JOINT_STATE + GAIT_STATE + CALIB_CMD -> EST_STATE (and
// EST_STATE_BASELINE). Wiring only: the messages are checked and decoded into
// estimation::StateEstimatorInput, the estimator steps once per tick (its header has the pipeline
// and why joint states go by time stamp), its output is encoded and published. A calibration that
// succeeded is written to the calibration file (default <robot>/calibration.yaml), read at
// start-up (estimation::parseImuCalibration / formatImuCalibration).

#include "state_estimator.hpp"

#include <stride/calib_cmd_t.hpp>
#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_state_t.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "stride/common/params.hpp"
#include "stride/estimation/imu_calibration.hpp"
#include "stride/math/rotations.hpp"
#include "stride/model/robot_model.hpp"
#include "stride/node/options.hpp"
#include "stride/node/robot_info.hpp"
#include "stride/node/wire_vectors.hpp"

namespace stride::processes {

namespace {

using estimation::ImuCalibrationKind;

static_assert(static_cast<int8_t>(ImuCalibrationKind::kGyroScaleLow) ==
                  calib_cmd_t::GYRO_SCALE_LOW &&
              static_cast<int8_t>(ImuCalibrationKind::kGyroScaleHigh) ==
                  calib_cmd_t::GYRO_SCALE_HIGH &&
              static_cast<int8_t>(ImuCalibrationKind::kOrientationOffset) ==
                  calib_cmd_t::ORIENTATION_OFFSET &&
              static_cast<int8_t>(ImuCalibrationKind::kGyroBias) == calib_cmd_t::GYRO_BIAS);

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

using node::put3;
using node::putQ;
using node::v3;
void putFused(const math::FusedAngles& f, est_state_t& m) {
    m.fused_yaw_rad = f.fused_yaw;
    m.fused_pitch_rad = f.fused_pitch;
    m.fused_roll_rad = f.fused_roll;
    m.fused_hemi = f.hemi;
}

estimation::ImuCalibration loadCalibration(const std::string& path,
                                           const Eigen::Quaterniond& nominal_imu_to_trunk) {
    if (!std::filesystem::exists(path)) {
        std::fprintf(stderr, "state_estimator: no calibration file %s: nominal IMU model\n",
                     path.c_str());
        estimation::ImuCalibration c;
        c.imu_to_trunk = nominal_imu_to_trunk;
        return c;
    }
    auto c = estimation::parseImuCalibration(common::Config::loadFile(path), nominal_imu_to_trunk);
    std::fprintf(stderr, "state_estimator: calibration from %s\n", path.c_str());
    return c;
}

// Written to a temporary file and renamed, so a crash never leaves half a calibration.
void saveCalibration(const std::string& path, const estimation::ImuCalibration& c,
                     const std::string& note) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream o(tmp);
        o << estimation::formatImuCalibration(c, note);
        if (!o) throw std::runtime_error("cannot write the calibration file " + tmp);
    }
    std::filesystem::rename(tmp, path);
}

struct Settings {
    node::RobotInfo robot;
    std::shared_ptr<const model::RobotModel> model;
    StateEstimatorProcessParams params;
    estimation::StateEstimatorRobot robot_geometry;
    std::string calib_path;
    estimation::ImuCalibration calibration;
};

class StateEstimatorProcess : public node::Process {
  public:
    StateEstimatorProcess(node::Node& n, Settings s)
        : node_(n),
          s_(std::move(s)),
          estimator_(*s_.model, s_.params.estimator, s_.robot_geometry, s_.calibration) {
        n.subscribe<imu_t>(
            "IMU",
            [this](const imu_t& m) {
                in_.imu.push_back({m.utime, v3(m.gyro_rad_s), v3(m.accel_m_s2), m.temperature_c});
            },
            checkImu);
        n.subscribe<joint_state_t>(
            "JOINT_STATE",
            [this](const joint_state_t& m) {
                in_.joint_states.push_back(
                    {m.utime, node::mapJoints(s_.robot, m.name), m.position_rad, m.velocity_rad_s});
            },
            checkJoints);
        n.subscribe<gait_state_t>("GAIT_STATE", [this](const gait_state_t& m) {
            in_.gait_states.push_back({m.utime, m.walking != 0});
        });
        n.subscribe<calib_cmd_t>(
            "CALIB_CMD", [this](const calib_cmd_t& m) { onCalibCmd(m); }, checkCalib);
    }

    void tick(int64_t now_us) override {
        in_.now_us = now_us;
        const auto& out = estimator_.step(in_);
        in_.imu.clear();
        in_.joint_states.clear();
        in_.gait_states.clear();
        for (const auto& e : out.calibration_events) onCalibrationDone(e);
        encode(out);
        node_.publish("EST_STATE", est_);
        if (s_.params.publish_baseline) {
            base_ = est_;
            putQ(out.baseline_orientation, base_.quat_wxyz);
            putFused(out.baseline_fused, base_);
            put3(out.baseline_gyro_bias_rad_s, base_.gyro_bias_rad_s);
            node_.publish("EST_STATE_BASELINE", base_);
        }
    }

  private:
    void onCalibCmd(const calib_cmd_t& m) {
        const std::string why = estimator_.startCalibration(static_cast<ImuCalibrationKind>(m.kind),
                                                            m.duration_s, m.reference_angle_rad);
        if (!why.empty()) {
            std::fprintf(stderr, "state_estimator: CALIB_CMD refused: %s\n", why.c_str());
            return node_.reject("CALIB_CMD", "refused");
        }
        std::fprintf(stderr, "state_estimator: calibration %d started (%.1f s)\n", m.kind,
                     m.duration_s);
    }

    void onCalibrationDone(const estimation::ImuCalibrationEvent& e) {
        if (!e.ok) {
            std::fprintf(stderr, "state_estimator: %s\n", e.message.c_str());
            return;
        }
        try {
            saveCalibration(s_.calib_path, estimator_.calibration(), e.message);
            std::fprintf(stderr, "state_estimator: %s -> %s\n", e.message.c_str(),
                         s_.calib_path.c_str());
        } catch (const std::exception& ex) {
            // In use until the restart; a read-only disk must not stop the estimator.
            std::fprintf(stderr, "state_estimator: %s, not saved: %s\n", e.message.c_str(),
                         ex.what());
            node_.counters().increment("calibration_not_saved");
        }
    }

    // EST_STATE from the estimator's output; the kinematic and stance fields keep their last
    // values (zero before the first joint state / with the stance frame off).
    void encode(const estimation::StateEstimatorOutput& out) {
        est_.utime = out.utime_us;
        est_.source_utime = out.source_utime_us;
        putQ(out.orientation, est_.quat_wxyz);
        putFused(out.fused, est_);
        put3(out.angular_velocity_rad_s, est_.angular_velocity_rad_s);
        put3(out.gyro_bias_rad_s, est_.gyro_bias_rad_s);
        if (out.have_joints) {
            const auto& k = out.kinematics;
            put3(k.com_pos_m, est_.com_pos_m);
            put3(k.com_vel_m_s, est_.com_vel_m_s);
            put3(k.dcm_m, est_.dcm_m);
            est_.trunk_height_m = k.trunk_height_m;
            est_.support_foot = common::toWire(k.support_foot);
            est_.contact_left = k.contact_left;
            est_.contact_right = k.contact_right;
            est_.num_joints = static_cast<int32_t>(s_.robot.joint_names.size());
            est_.joint_name = s_.robot.joint_names;
            est_.joint_pos_rad.assign(out.q.data(), out.q.data() + out.q.size());
            est_.joint_vel_rad_s.assign(out.qd.data(), out.qd.data() + out.qd.size());
        }
        if (out.have_stance) {
            const auto& sf = out.stance;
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
        est_.omega0_rad_s = out.omega0_rad_s;
        est_.estimator_converged = out.converged;
        est_.calibration_state = static_cast<int8_t>(out.calibration_running);
    }

    node::Node& node_;
    const Settings s_;
    estimation::StateEstimator estimator_;
    estimation::StateEstimatorInput in_;  // what arrived since the last tick
    est_state_t est_{};
    est_state_t base_{};
};

}  // namespace

node::ProcessSpec stateEstimatorSpec(const node::ProcessArgs& args) {
    const std::string name = "state_estimator";
    auto cfg = node::loadProcessSection(args, name);
    auto opts = node::nodeOptions(name, args, cfg);
    Settings s;
    s.params = common::readParams<StateEstimatorProcessParams>(cfg);
    s.robot = node::loadRobotInfo(args.robot_dir);
    s.calib_path = s.params.calibration_file.empty() ? s.robot.dir + "/calibration.yaml"
                                                     : s.params.calibration_file;
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);

    // Robot: nominal IMU mounting (robot.yaml imu.rpy_rad: IMU axes relative to the trunk, ZYX)
    // and position, the sole offset and trunk link; the model for the kinematics.
    const auto robot_yaml = common::Config::loadFile(s.robot.dir + "/robot.yaml");
    const auto imu = robot_yaml.optionalSection("imu");
    const auto rpy = imu.getVector("rpy_rad", 3, {0, 0, 0});
    const Eigen::Quaterniond nominal_offset = math::quatFromEuler({rpy[2], rpy[1], rpy[0]});
    const auto p = imu.getVector("position_m", 3, {0, 0, 0});
    auto& geo = s.robot_geometry;
    geo.imu_position_m = Eigen::Vector3d(p[0], p[1], p[2]);
    geo.sole_below_ankle_m = robot_yaml.section("robot").getInRange(
        "sole_below_ankle_m", geo.sole_below_ankle_m, 0.0, 1.0);
    geo.trunk_link = robot_yaml.section("robot").get<std::string>("trunk_link", geo.trunk_link);
    geo.halt_q = Eigen::Map<const Eigen::VectorXd>(
        s.robot.halt_positions_rad.data(),
        static_cast<Eigen::Index>(s.robot.halt_positions_rad.size()));
    s.model = std::make_shared<const model::RobotModel>(
        model::RobotModel::fromUrdfFile(s.robot.urdf_path, s.robot.joint_names));
    s.calibration = loadCalibration(s.calib_path, nominal_offset);
    // Built once here, so bad parameters or a model without the links fail before the loop.
    estimation::StateEstimator check(*s.model, s.params.estimator, geo, s.calibration);
    return {opts, [s](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<StateEstimatorProcess>(n, s);
            }};
}

}  // namespace stride::processes
