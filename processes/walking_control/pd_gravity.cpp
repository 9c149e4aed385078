#include "pd_gravity.hpp"

#include <stride/est_state_t.hpp>
#include <stride/gait_state_t.hpp>
#include <stride/joint_cmd_t.hpp>

#include <cmath>
#include <map>

#include "stride/model/robot_model.hpp"

namespace stride::walking_control {

PdGravitySettings pdGravitySettings(const common::Config& section) {
    PdGravitySettings s;
    for (const auto& g : section.sectionList("gains")) {
        PdGravityGains e;
        e.joints = g.get<std::vector<std::string>>("joints");
        e.stiffness_nm_rad = g.getInRange("stiffness_nm_rad", 0.0, 1e4);
        e.damping_nm_s_rad = g.getInRange("damping_nm_s_rad", 0.0, 1e3);
        s.gains.push_back(std::move(e));
    }
    using Ref = control::PdGravityHoldParams::GravityReference;
    const auto ref = section.get<std::string>("gravity_reference", "feet_flat");
    if (ref == "feet_flat")
        s.gravity_reference = Ref::kFeetFlat;
    else if (ref == "attitude")
        s.gravity_reference = Ref::kAttitude;
    else if (ref == "upright_trunk")
        s.gravity_reference = Ref::kUprightTrunk;
    else
        section.fail("gravity_reference", "must be feet_flat, attitude or upright_trunk");
    s.est_timeout_s = section.getInRange("est_timeout_s", s.est_timeout_s, 0.001, 10.0);
    return s;
}

namespace {

// num_joints 0: the estimator has no joint state yet (not an error; the message is skipped).
std::string checkEst(const est_state_t& m, std::size_t joints) {
    if (!node::allFinite(m.quat_wxyz, 4) || !node::allFinite(m.joint_pos_rad)) return "nan";
    if (m.num_joints != 0 && static_cast<std::size_t>(m.num_joints) != joints) return "size";
    return "";
}

}  // namespace

int runPdGravity(const node::NodeOptions& opts, const node::RobotInfo& robot,
                 const PdGravitySettings& settings) {
    if (robot.control_mode != actuation::ControlMode::kTorque)
        throw common::ConfigError(
            "walking_control.controller: pd_gravity needs a torque-controlled robot (robot.yaml "
            "servo.control_mode: torque); " +
            robot.dir + " has position servos");
    const std::size_t nj = robot.joint_names.size();
    control::PdGravityHoldParams hp;
    hp.gravity_reference = settings.gravity_reference;
    const auto robot_yaml = common::Config::loadFile(robot.dir + "/robot.yaml").section("robot");
    hp.sole_below_ankle_m = robot_yaml.getInRange("sole_below_ankle_m", 0.0, 1.0);
    hp.trunk_link = robot_yaml.get<std::string>("trunk_link", "trunk");
    const auto feet = robot_yaml.get<std::vector<std::string>>(
        "foot_links", std::vector<std::string>{"left_foot", "right_foot"});
    if (feet.size() != 2) robot_yaml.fail("foot_links", "must list exactly two links");
    hp.support_links = feet;
    hp.stiffness_nm_rad.assign(nj, -1.0);
    hp.damping_nm_s_rad.assign(nj, 0.0);
    for (const auto& g : settings.gains) {
        for (const auto& j : g.joints) {
            const int i = node::mapJoints(robot, {j})[0];
            if (i < 0)
                throw common::ConfigError("walking_control.pd_gravity.gains: '" + j +
                                          "' is not a joint of " + robot.dir);
            if (hp.stiffness_nm_rad[static_cast<std::size_t>(i)] >= 0.0)
                throw common::ConfigError("walking_control.pd_gravity.gains: '" + j +
                                          "' is in two entries");
            hp.stiffness_nm_rad[static_cast<std::size_t>(i)] = g.stiffness_nm_rad;
            hp.damping_nm_s_rad[static_cast<std::size_t>(i)] = g.damping_nm_s_rad;
        }
    }
    for (std::size_t i = 0; i < nj; ++i) {
        if (hp.stiffness_nm_rad[i] < 0.0)
            throw common::ConfigError("walking_control.pd_gravity.gains: joint '" +
                                      robot.joint_names[i] + "' has no gains");
    }
    const auto model = model::RobotModel::fromUrdfFile(robot.urdf_path, robot.joint_names);
    const Eigen::VectorXd halt = Eigen::Map<const Eigen::VectorXd>(robot.halt_positions_rad.data(),
                                                                   static_cast<Eigen::Index>(nj));
    control::PdGravityHold hold(model, hp, halt);

    node::Node n(opts);
    est_state_t est{};
    bool have_est = false;
    n.subscribe<est_state_t>(
        "EST_STATE",
        [&](const est_state_t& m) {
            if (m.num_joints == 0) return;
            // EST_STATE carries robot.yaml's joint order.
            if (m.joint_name != robot.joint_names) return n.reject("EST_STATE", "joint_order");
            est = m;
            have_est = true;
        },
        [nj](const est_state_t& m) { return checkEst(m, nj); });

    joint_cmd_t cmd{};
    cmd.num_joints = static_cast<int32_t>(nj);
    cmd.name = robot.joint_names;
    cmd.mode = joint_cmd_t::MODE_TORQUE;
    cmd.acceleration_rad_s2.assign(nj, 0.0);
    cmd.compliance.assign(nj, 0.0);
    cmd.support_coeff_left = 0.5;
    cmd.support_coeff_right = 0.5;
    cmd.use_feedforward = false;
    gait_state_t gs{};
    gs.controller = "pd_gravity";
    gs.support_coeff_left = 0.5;
    gs.support_coeff_right = 0.5;
    control::PdGravityHoldInput in;
    in.support = Eigen::Vector2d(0.5, 0.5);
    n.run([&](int64_t now) {
        const bool fresh = have_est && (now - est.utime) * 1e-6 <= settings.est_timeout_s;
        if (fresh) {
            in.q = Eigen::Map<const Eigen::VectorXd>(est.joint_pos_rad.data(),
                                                     static_cast<Eigen::Index>(nj));
            in.world_from_trunk = Eigen::Quaterniond(est.quat_wxyz[0], est.quat_wxyz[1],
                                                     est.quat_wxyz[2], est.quat_wxyz[3]);
            const auto& out = hold.step(in);
            const auto vec = [](const Eigen::VectorXd& v) {
                return std::vector<double>(v.data(), v.data() + v.size());
            };
            cmd.position_rad = vec(out.position_rad);
            cmd.velocity_rad_s = vec(out.velocity_rad_s);
            cmd.feedforward_torque_nm = vec(out.feedforward_torque_nm);
            cmd.stiffness_nm_rad = vec(out.stiffness_nm_rad);
            cmd.damping_nm_s_rad = vec(out.damping_nm_s_rad);
            cmd.utime = now;
            cmd.source_utime = est.source_utime;
            n.publish("JOINT_CMD", cmd);
        }
        n.setState(fresh ? "ok" : "waiting for EST_STATE");
        gs.utime = now;
        gs.support_foot = est.support_foot;
        n.publish("GAIT_STATE", gs);
    });
    return 0;
}

}  // namespace stride::walking_control
