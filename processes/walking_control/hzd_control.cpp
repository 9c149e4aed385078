#include "hzd_control.hpp"

#include "stride/common/config.hpp"
#include "stride/common/params.hpp"
#include "stride/node/message_checks.hpp"
#include "stride/node/node.hpp"
#include "stride/node/options.hpp"
#include "stride/node/wire_vectors.hpp"

namespace stride::walking_control {

HzdControlSettings hzdControlSettings(const common::Config& section) {
    return common::readParams<HzdControlSettings>(section);
}

TorqueLaw hzdLaw(const std::string& controller) {
    if (controller == "zmp") return TorqueLaw::kZmp;
    if (controller == "classical") return TorqueLaw::kClassical;
    throw common::ConfigError("walking_control.controller: '" + controller +
                              "' is not a steering-paper law (zmp, classical)");
}

namespace {

hzd::ReferenceGait loadReference(const node::RobotInfo& robot, const std::string& file) {
    const std::string path = file.empty() || file[0] == '/' ? file : robot.dir + "/" + file;
    try {
        auto ref = hzd::ReferenceGait::readFile(path);
        if (ref.jointNames() != robot.joint_names)
            throw common::ConfigError("walking_control.hzd.reference_file: " + path +
                                      " has another joint order than robot.yaml");
        return ref;
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const common::ConfigError*>(&e)) throw;
        throw common::ConfigError(std::string("walking_control.hzd.reference_file: ") + e.what());
    }
}

std::unique_ptr<hzd::TorqueWalker> makeWalker(const node::RobotInfo& robot, TorqueLaw law,
                                              const HzdControlSettings& settings) {
    if (!robot.torqueControlled())
        throw common::ConfigError(
            "walking_control.controller: zmp / classical need a torque-controlled robot "
            "(robot.yaml servo.control_mode: torque); " +
            robot.dir + " has position servos");
    auto model = model::RobotModel::fromUrdfFile(robot.urdf_path, robot.joint_names);
    std::vector<hzd::DriveFriction> friction;
    Eigen::VectorXd torque_limit(static_cast<Eigen::Index>(robot.joint_names.size()));
    for (std::size_t i = 0; i < robot.joint_names.size(); ++i) {
        friction.push_back(robot.drives[i].friction);
        torque_limit[static_cast<Eigen::Index>(i)] = robot.limits[i].max_torque_nm;
    }
    try {
        return std::make_unique<hzd::TorqueWalker>(
            std::move(model), loadReference(robot, settings.reference_file),
            hzd::soleOf(robot.body), std::move(friction), torque_limit, law, settings.walker);
    } catch (const std::invalid_argument& e) {
        throw common::ConfigError(std::string("walking_control: ") + e.what());
    }
}

}  // namespace

HzdControl::HzdControl(node::Node& n, const node::RobotInfo& robot, TorqueLaw law,
                       const HzdControlSettings& settings)
    : node_(n), robot_(robot), settings_(settings), walker_(makeWalker(robot, law, settings)) {
    const std::size_t nj = robot_.joint_names.size();
    n.subscribe<est_state_t>(
        "EST_STATE", [this](const est_state_t& m) { onEst(m); },
        [nj](const est_state_t& m) { return node::checkEstStateJoints(m, nj); });

    const std::string name = law == TorqueLaw::kZmp ? "zmp" : "classical";
    cmd_.num_joints = static_cast<int32_t>(nj);
    cmd_.name = robot_.joint_names;
    cmd_.mode = joint_cmd_t::MODE_TORQUE;
    cmd_.acceleration_rad_s2.assign(nj, 0.0);
    cmd_.compliance.assign(nj, 0.0);
    cmd_.stiffness_nm_rad.assign(nj, settings_.stiffness_nm_rad);
    cmd_.damping_nm_s_rad.assign(nj, settings_.damping_nm_s_rad);
    cmd_.use_feedforward = false;
    hs_.law = name;
    hs_.theta_section_rad = walker_->reference().thetaSection();
    gs_.controller = name;
}

void HzdControl::onEst(const est_state_t& m) {
    if (m.num_joints == 0) return;
    // EST_STATE carries robot.yaml's joint order.
    if (m.joint_name != robot_.joint_names) return node_.reject("EST_STATE", "joint_order");
    est_ = m;
    have_est_ = true;
}

void HzdControl::publishState(int64_t now_us, int8_t status) {
    hs_.utime = now_us;
    hs_.status = status;
    node_.publish("HZD_STATE", hs_);
    gs_.utime = now_us;
    gs_.walking = status == hzd_state_t::STATUS_OK;
    gs_.support_foot = hs_.stance;
    gs_.support_coeff_left = hs_.stance == hzd_state_t::SIDE_LEFT ? 1.0 : 0.0;
    gs_.support_coeff_right = 1.0 - gs_.support_coeff_left;
    node_.publish("GAIT_STATE", gs_);
}

void HzdControl::tick(int64_t now_us) {
    const bool fresh = have_est_ && (now_us - est_.utime) * 1e-6 <= settings_.est_timeout_s;
    if (!fresh) {
        node_.setState("waiting for EST_STATE");
        walker_->reset();  // no JOINT_CMD this tick
        return publishState(now_us, hzd_state_t::STATUS_NO_ESTIMATE);
    }
    const auto n = static_cast<Eigen::Index>(robot_.joint_names.size());
    in_.q = Eigen::Map<const Eigen::VectorXd>(est_.joint_pos_rad.data(), n);
    in_.qd = Eigen::Map<const Eigen::VectorXd>(est_.joint_vel_rad_s.data(), n);
    in_.t_s = static_cast<double>(est_.utime) * 1e-6;
    in_.estimator_stance =
        common::fromWire(est_.support_foot).side;  // checked by checkEstStateJoints
    in_.contact_left = est_.contact_left;
    in_.contact_right = est_.contact_right;
    const auto& out = walker_->step(in_);
    const int8_t status =
        out.status == hzd::TorqueWalkerStatus::kSingular       ? hzd_state_t::STATUS_SINGULAR
        : out.status == hzd::TorqueWalkerStatus::kInvalidInput ? hzd_state_t::STATUS_INVALID_INPUT
                                                               : hzd_state_t::STATUS_OK;
    const auto& st = out.stance;
    for (int k = 0; k < 2; ++k) {
        hs_.zmp_m[k] = out.zmp_m[k];
        hs_.zmp_desired_m[k] = out.zmp_desired_m[k];
    }
    hs_.rcond = out.rcond;
    hs_.source_utime = est_.source_utime;
    hs_.stance = common::toWire(st.stance);
    hs_.step_started = st.step_started;
    hs_.switch_cause = static_cast<int8_t>(st.cause);
    hs_.steps = st.steps;
    hs_.time_in_step_s = st.time_in_step_s;
    hs_.theta_rad = st.theta;
    hs_.theta_rate_rad_s = out.theta_rate_rad_s;
    hs_.phase = out.phase;
    hs_.theta_rate_error_rad_s = out.theta_rate_error_rad_s;
    hs_.q2_error_rad = out.q2_error_rad;
    hs_.q2_rate_error_rad_s = out.q2_rate_error_rad_s;
    for (int c = 0; c < 4; ++c) hs_.swing_corner_height_m[c] = st.swing_corner_heights_m[c];
    hs_.max_torque_ratio = out.max_torque_ratio;

    if (status != hzd_state_t::STATUS_OK) {
        // No torques to send: no JOINT_CMD, servo_driver's timeout damps the drives.
        node_.setState("no torques: A singular or invalid state");
        return publishState(now_us, status);
    }
    cmd_.position_rad = node::toVector(out.position_ref_rad);
    cmd_.velocity_rad_s = node::toVector(out.velocity_ref_rad_s);
    cmd_.acceleration_rad_s2 = node::toVector(out.qdd);
    cmd_.feedforward_torque_nm = node::toVector(out.tau);
    cmd_.utime = now_us;
    cmd_.source_utime = est_.source_utime;
    node_.publish("JOINT_CMD", cmd_);
    node_.setState("ok");
    publishState(now_us, status);
}

std::function<std::unique_ptr<node::Process>(node::Node&)> hzdControlFactory(
    const node::RobotInfo& robot, TorqueLaw law, const HzdControlSettings& settings) {
    return [robot, law, settings](node::Node& n) -> std::unique_ptr<node::Process> {
        return std::make_unique<HzdControl>(n, robot, law, settings);
    };
}

}  // namespace stride::walking_control
