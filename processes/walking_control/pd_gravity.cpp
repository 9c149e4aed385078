#include "pd_gravity.hpp"

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/joint_cmd_t.hpp>

#include <cmath>
#include <map>
#include <memory>

#include "stride/model/robot_model.hpp"
#include "stride/node/message_checks.hpp"
#include "stride/node/wire_vectors.hpp"

namespace stride::walking_control {

PdGravitySettings pdGravitySettings(const common::Config& section) {
    auto s = common::readParams<PdGravitySettings>(section);
    for (const auto& g : section.sectionList("gains")) {
        for (const char* key : {"stiffness_nm_rad", "damping_nm_s_rad"})
            if (!g.has(key)) g.fail(key, "missing required key");
        auto e = common::readParams<PdGravityGains>(g);
        e.joints = g.get<std::vector<std::string>>("joints");
        s.gains.push_back(std::move(e));
    }
    return s;
}

namespace {

class PdGravityControl : public node::Process {
  public:
    PdGravityControl(node::Node& n, node::RobotInfo robot, PdGravitySettings settings,
                     std::shared_ptr<const model::RobotModel> model,
                     const control::PdGravityHoldParams& hold_params)
        : node_(n),
          robot_(std::move(robot)),
          settings_(std::move(settings)),
          model_(std::move(model)),
          hold_(*model_, hold_params,
                Eigen::Map<const Eigen::VectorXd>(
                    robot_.halt_positions_rad.data(),
                    static_cast<Eigen::Index>(robot_.halt_positions_rad.size()))) {
        const std::size_t nj = robot_.joint_names.size();
        n.subscribe<est_state_t>(
            "EST_STATE",
            [this](const est_state_t& m) {
                if (m.num_joints == 0) return;
                // EST_STATE carries robot.yaml's joint order.
                if (m.joint_name != robot_.joint_names)
                    return node_.reject("EST_STATE", "joint_order");
                est_ = m;
                have_est_ = true;
            },
            [nj](const est_state_t& m) { return node::checkEstStateJoints(m, nj); });
        cmd_.num_joints = static_cast<int32_t>(nj);
        cmd_.name = robot_.joint_names;
        cmd_.mode = joint_cmd_t::MODE_TORQUE;
        cmd_.acceleration_rad_s2.assign(nj, 0.0);
        cmd_.compliance.assign(nj, 0.0);
        cmd_.support_coeff_left = 0.5;
        cmd_.support_coeff_right = 0.5;
        cmd_.use_feedforward = false;
        gs_.controller = "pd_gravity";
        gs_.support_coeff_left = 0.5;
        gs_.support_coeff_right = 0.5;
        in_.support = Eigen::Vector2d(0.5, 0.5);
    }

    void tick(int64_t now) override {
        const auto nj = static_cast<Eigen::Index>(robot_.joint_names.size());
        const bool fresh = have_est_ && (now - est_.utime) * 1e-6 <= settings_.est_timeout_s;
        if (fresh) {
            in_.q = Eigen::Map<const Eigen::VectorXd>(est_.joint_pos_rad.data(), nj);
            in_.world_from_trunk = Eigen::Quaterniond(est_.quat_wxyz[0], est_.quat_wxyz[1],
                                                      est_.quat_wxyz[2], est_.quat_wxyz[3]);
            const auto& out = hold_.step(in_);
            cmd_.position_rad = node::toVector(out.position_rad);
            cmd_.velocity_rad_s = node::toVector(out.velocity_rad_s);
            cmd_.feedforward_torque_nm = node::toVector(out.feedforward_torque_nm);
            cmd_.stiffness_nm_rad = node::toVector(out.stiffness_nm_rad);
            cmd_.damping_nm_s_rad = node::toVector(out.damping_nm_s_rad);
            cmd_.utime = now;
            cmd_.source_utime = est_.source_utime;
            node_.publish("JOINT_CMD", cmd_);
        }
        node_.setState(fresh ? "ok" : "waiting for EST_STATE");
        gs_.utime = now;
        gs_.support_foot = est_.support_foot;
        node_.publish("GAIT_STATE", gs_);
    }

  private:
    node::Node& node_;
    const node::RobotInfo robot_;
    const PdGravitySettings settings_;
    const std::shared_ptr<const model::RobotModel> model_;  // hold_ refers to it
    control::PdGravityHold hold_;
    est_state_t est_{};
    bool have_est_ = false;
    joint_cmd_t cmd_{};
    gait_state_t gs_{};
    control::PdGravityHoldInput in_;
};

}  // namespace

ProcessFactory pdGravityFactory(const node::RobotInfo& robot, const PdGravitySettings& settings) {
    if (robot.servo.control_mode != actuation::ControlMode::kTorque)
        throw common::ConfigError(
            "walking_control.controller: pd_gravity needs a torque-controlled robot (robot.yaml "
            "servo.control_mode: torque); " +
            robot.dir + " has position servos");
    const std::size_t nj = robot.joint_names.size();
    control::PdGravityHoldParams hp;
    hp.gravity_reference = settings.gravity_reference;
    hp.sole_below_ankle_m = robot.body.sole_below_ankle_m;
    hp.trunk_link = robot.body.trunk_link;
    hp.support_links.assign(robot.foot_links.begin(), robot.foot_links.end());
    try {
        control::assignJointGains(robot.joint_names, settings.gains, hp);
    } catch (const std::invalid_argument& e) {
        throw common::ConfigError("walking_control.pd_gravity.gains: " + std::string(e.what()) +
                                  " (" + robot.dir + ")");
    }
    const auto model = std::make_shared<const model::RobotModel>(
        model::RobotModel::fromUrdfFile(robot.urdf_path, robot.joint_names));
    // The hold checks its parameters against the model: build one here so that a bad
    // configuration fails before the node starts.
    control::PdGravityHold check(
        *model, hp,
        Eigen::VectorXd::Map(robot.halt_positions_rad.data(), static_cast<Eigen::Index>(nj)));
    return [robot, settings, model, hp](node::Node& n) -> std::unique_ptr<node::Process> {
        return std::make_unique<PdGravityControl>(n, robot, settings, model, hp);
    };
}

}  // namespace stride::walking_control
