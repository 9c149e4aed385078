// state_estimator: IMU + JOINT_STATE + GAIT_STATE + CALIB_CMD -> EST_STATE (and
// EST_STATE_BASELINE). Wiring only: the messages are checked and decoded into
// estimation::StateEstimatorInput, the estimator steps once per tick (its header has the pipeline
// and why joint states go by time stamp), its output is encoded and published. A calibration that
// succeeded is written to the calibration file (default <robot>/calibration.yaml), read at
// start-up (estimation::parseImuCalibration / formatImuCalibration).

#include "state_estimator.hpp"

#include "est_state_encoding.hpp"

#include <stride/calib_cmd_t.hpp>
#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/imu_t.hpp>
#include <stride/joint_state_t.hpp>

#include <cstdio>
#include <memory>
#include <vector>

#include "stride/common/params.hpp"
#include "stride/estimation/imu_calibration.hpp"
#include "stride/model/robot_model.hpp"
#include "stride/node/message_checks.hpp"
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

using node::v3;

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
            node::checkImu);
        n.subscribe<joint_state_t>(
            "JOINT_STATE",
            [this](const joint_state_t& m) {
                in_.joint_states.push_back(
                    {m.utime, node::mapJoints(s_.robot, m.name), m.position_rad, m.velocity_rad_s});
            },
            node::checkJointState);
        n.subscribe<gait_state_t>(
            "GAIT_STATE",
            [this](const gait_state_t& m) {
                in_.gait_states.push_back({m.utime, m.walking != 0});
            },
            node::checkGaitState);
        n.subscribe<calib_cmd_t>(
            "CALIB_CMD", [this](const calib_cmd_t& m) { onCalibCmd(m); }, node::checkCalibCmd);
    }

    void tick(int64_t now_us) override {
        in_.now_us = now_us;
        const auto& out = estimator_.step(in_);
        in_.imu.clear();
        in_.joint_states.clear();
        in_.gait_states.clear();
        for (const auto& e : out.calibration_events) onCalibrationDone(e);
        encodeEstState(out, s_.robot.joint_names, est_);
        node_.publish("EST_STATE", est_);
        if (s_.params.publish_baseline) {
            base_ = est_;
            encodeBaseline(out, base_);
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
            estimation::saveImuCalibrationFile(s_.calib_path, estimator_.calibration(), e.message);
            std::fprintf(stderr, "state_estimator: %s -> %s\n", e.message.c_str(),
                         s_.calib_path.c_str());
        } catch (const std::exception& ex) {
            // In use until the restart; a read-only disk must not stop the estimator.
            std::fprintf(stderr, "state_estimator: %s, not saved: %s\n", e.message.c_str(),
                         ex.what());
            node_.counters().increment("calibration_not_saved");
        }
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

    // Robot: IMU mounting, sole offset and trunk link (robot.yaml); the model for the kinematics.
    const auto robot_file = estimation::stateEstimatorRobot(s.robot);
    s.robot_geometry = robot_file.geometry;
    s.robot_geometry.halt_q = Eigen::Map<const Eigen::VectorXd>(
        s.robot.halt_positions_rad.data(),
        static_cast<Eigen::Index>(s.robot.halt_positions_rad.size()));
    s.model = std::make_shared<const model::RobotModel>(
        model::RobotModel::fromUrdfFile(s.robot.urdf_path, s.robot.joint_names));
    const auto loaded =
        estimation::loadImuCalibrationFile(s.calib_path, robot_file.nominal_imu_to_trunk);
    std::fprintf(stderr, "state_estimator: %s %s\n",
                 loaded.from_file ? "calibration from" : "nominal IMU model, no calibration file",
                 s.calib_path.c_str());
    s.calibration = loaded.calibration;
    // Built once here, so bad parameters or a model without the links fail before the loop.
    estimation::StateEstimator check(*s.model, s.params.estimator, s.robot_geometry, s.calibration);
    return {opts, [s](node::Node& n) -> std::unique_ptr<node::Process> {
                return std::make_unique<StateEstimatorProcess>(n, s);
            }};
}

}  // namespace stride::processes
