#include "hzd_control.hpp"

#include <algorithm>
#include <cmath>

#include "stride/common/config.hpp"
#include "stride/common/params.hpp"
#include "stride/node/node.hpp"
#include "stride/node/options.hpp"

namespace stride::walking_control {

HzdControlSettings hzdControlSettings(const common::Config& section) {
    return common::readParams<HzdControlSettings>(section);
}

HzdLaw hzdLaw(const std::string& controller) {
    if (controller == "zmp") return HzdLaw::kZmp;
    if (controller == "classical") return HzdLaw::kClassical;
    throw common::ConfigError("walking_control.controller: '" + controller +
                              "' is not a steering-paper law (zmp, classical)");
}

hzd::SoleGeometry soleFromRobotYaml(const std::string& robot_dir) {
    const auto r = common::Config::loadFile(robot_dir + "/robot.yaml").section("robot");
    const auto size = r.getVector("foot_size_m", 3, {});
    const auto centre = r.getVector("foot_centre_offset_m", 3, {});
    hzd::SoleGeometry s;
    s.x_min_m = centre[0] - 0.5 * size[0];
    s.x_max_m = centre[0] + 0.5 * size[0];
    s.y_min_m = centre[1] - 0.5 * size[1];
    s.y_max_m = centre[1] + 0.5 * size[1];
    s.height_m = r.getInRange("sole_below_ankle_m", 0.0, 1.0);
    if (!(s.x_max_m > s.x_min_m && s.y_max_m > s.y_min_m))
        r.fail("foot_size_m", "the sole must have a positive length and width");
    return s;
}

namespace {

// num_joints 0: the estimator has no joint state yet (skipped, not an error).
std::string checkEst(const est_state_t& m, std::size_t joints) {
    if (!node::allFinite(m.joint_pos_rad) || !node::allFinite(m.joint_vel_rad_s)) return "nan";
    if (m.num_joints != 0 && static_cast<std::size_t>(m.num_joints) != joints) return "size";
    if (m.joint_pos_rad.size() != m.joint_vel_rad_s.size()) return "size";
    if (!common::fromWire(m.support_foot).ok) return "range";
    return "";
}

model::RobotModel loadModel(const node::RobotInfo& robot) {
    if (robot.control_mode != actuation::ControlMode::kTorque)
        throw common::ConfigError(
            "walking_control.controller: zmp / classical need a torque-controlled robot "
            "(robot.yaml servo.control_mode: torque); " +
            robot.dir + " has position servos");
    return model::RobotModel::fromUrdfFile(robot.urdf_path, robot.joint_names);
}

hzd::BipedRoles makeRoles(const model::RobotModel& m) {
    try {
        return hzd::BipedRoles(m, hzd::LegNames::withPrefix("left_"),
                               hzd::LegNames::withPrefix("right_"));
    } catch (const std::invalid_argument& e) {
        throw common::ConfigError(std::string("walking_control: ") + e.what());
    }
}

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

// The drives' friction per joint (robot.yaml servo.groups; the simulator's servo model reads the
// same keys).
std::vector<hzd::DriveFriction> frictionFromRobotYaml(const node::RobotInfo& robot) {
    std::vector<hzd::DriveFriction> out(robot.joint_names.size());
    const auto groups =
        common::Config::loadFile(robot.dir + "/robot.yaml").section("servo").section("groups");
    for (const auto& kv : groups.node()) {
        const auto g = groups.section(kv.first.as<std::string>());
        hzd::DriveFriction f;
        f.viscous_nm_s_rad = g.getInRange("viscous_friction_nm_s_rad", 0.0, 0.0, 100.0);
        f.coulomb_nm = g.getInRange("coulomb_friction_nm", 0.0, 0.0, 100.0);
        f.static_nm = g.getInRange("static_friction_nm", 0.0, 0.0, 100.0);
        f.stribeck_rad_s = g.getInRange("stribeck_velocity_rad_s", 0.1, 1e-6, 100.0);
        for (const auto& j : g.get<std::vector<std::string>>("joints", {})) {
            const int i = node::mapJoints(robot, {j})[0];
            if (i >= 0) out[static_cast<std::size_t>(i)] = f;
        }
    }
    return out;
}

std::vector<double> toStd(const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

HzdControl::HzdControl(node::Node& n, const node::RobotInfo& robot, HzdLaw law,
                       const HzdControlSettings& settings)
    : node_(n),
      robot_(robot),
      law_(law),
      settings_(settings),
      model_(loadModel(robot)),
      roles_(makeRoles(model_)),
      ref_(loadReference(robot, settings.reference_file)),
      sole_(soleFromRobotYaml(robot.dir)),
      tracker_(model_, roles_, ref_, sole_, settings.stance),
      predictor_(model_, roles_, settings.latency),
      friction_(frictionFromRobotYaml(robot), settings.friction) {
    const std::size_t nj = robot_.joint_names.size();
    if (law_ == HzdLaw::kZmp)
        zmp_ = std::make_unique<hzd::ZmpController>(model_, roles_, ref_, sole_.height_m,
                                                    settings_.zmp);
    else
        classical_ = std::make_unique<hzd::ComputedTorqueController>(model_, roles_, ref_,
                                                                     settings_.classical);
    torque_limit_.resize(static_cast<Eigen::Index>(nj));
    for (std::size_t i = 0; i < nj; ++i)
        torque_limit_[static_cast<Eigen::Index>(i)] = robot_.limits[i].max_torque_nm;
    n.subscribe<est_state_t>(
        "EST_STATE", [this](const est_state_t& m) { onEst(m); },
        [nj](const est_state_t& m) { return checkEst(m, nj); });

    const std::string name = law_ == HzdLaw::kZmp ? "zmp" : "classical";
    cmd_.num_joints = static_cast<int32_t>(nj);
    cmd_.name = robot_.joint_names;
    cmd_.mode = joint_cmd_t::MODE_TORQUE;
    cmd_.acceleration_rad_s2.assign(nj, 0.0);
    cmd_.compliance.assign(nj, 0.0);
    cmd_.stiffness_nm_rad.assign(nj, settings_.stiffness_nm_rad);
    cmd_.damping_nm_s_rad.assign(nj, settings_.damping_nm_s_rad);
    cmd_.use_feedforward = false;
    hs_.law = name;
    hs_.theta_section_rad = ref_.thetaSection();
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
        predictor_.reset();  // no JOINT_CMD this tick: the torque history has a gap
        return publishState(now_us, hzd_state_t::STATUS_NO_ESTIMATE);
    }
    const auto n = static_cast<Eigen::Index>(robot_.joint_names.size());
    track_in_.q = Eigen::Map<const Eigen::VectorXd>(est_.joint_pos_rad.data(), n);
    const Eigen::VectorXd qd = Eigen::Map<const Eigen::VectorXd>(est_.joint_vel_rad_s.data(), n);
    track_in_.t_s = static_cast<double>(est_.utime) * 1e-6;
    track_in_.estimator_stance = common::fromWire(est_.support_foot).side;  // checked in checkEst
    track_in_.contact_left = est_.contact_left;
    track_in_.contact_right = est_.contact_right;
    const auto& st = tracker_.step(track_in_);
    // The laws act on the state their torque will meet, latency_ticks after the sample.
    const auto& pred = predictor_.step({track_in_.q, qd, st.stance, st.time_in_step_s});

    int8_t status = hzd_state_t::STATUS_OK;
    const Eigen::VectorXd* tau = nullptr;
    const Eigen::VectorXd* qdd = nullptr;
    if (law_ == HzdLaw::kZmp) {
        hzd::ZmpController::Input in;
        in.q = pred.q;
        in.qd = pred.qd;
        in.stance = st.stance;
        in.step_started = st.step_started;
        const auto& out = zmp_->step(in);
        if (out.status == hzd::ZmpControlStatus::kSingular) status = hzd_state_t::STATUS_SINGULAR;
        if (out.status == hzd::ZmpControlStatus::kInvalidInput)
            status = hzd_state_t::STATUS_INVALID_INPUT;
        for (int k = 0; k < 2; ++k) {
            hs_.zmp_m[k] = out.zmp[k];
            hs_.zmp_desired_m[k] = out.zmp_desired[k];
        }
        hs_.rcond = out.rcond;
        tau = &out.tau;
        qdd = &out.qdd;
    } else {
        hzd::ComputedTorqueController::Input in;
        in.q = pred.q;
        in.qd = pred.qd;
        in.stance = st.stance;
        in.step_started = st.step_started;
        in.time_in_step_s = st.time_in_step_s;
        const auto& out = classical_->step(in);
        if (!out.ok) status = hzd_state_t::STATUS_INVALID_INPUT;
        hs_.rcond = 0.0;
        tau = &out.tau;
        qdd = &out.qdd;
    }

    // The reference at the present θ: the errors the paper plots (Fig. 5, 9, 10).
    const hzd::StanceRoles& r = roles_.roles(st.stance);
    const double theta_rate = r.theta_coeff.dot(qd);
    ref_.atTheta(st.theta, st.stance, roles_.legExchange(), sample_);
    if (law_ == HzdLaw::kClassical)
        for (int k = 0; k < 2; ++k) hs_.zmp_desired_m[k] = sample_.zmp[k];
    hs_.source_utime = est_.source_utime;
    hs_.stance = common::toWire(st.stance);
    hs_.step_started = st.step_started;
    hs_.switch_cause = static_cast<int8_t>(st.cause);
    hs_.steps = st.steps;
    hs_.time_in_step_s = st.time_in_step_s;
    hs_.theta_rad = st.theta;
    hs_.theta_rate_rad_s = theta_rate;
    hs_.phase = sample_.s;
    hs_.theta_rate_error_rad_s = theta_rate - sample_.theta_rate_nom;
    hs_.q2_error_rad = track_in_.q[r.q2] - sample_.h[r.q2];
    hs_.q2_rate_error_rad_s = qd[r.q2] - sample_.dh[r.q2] * theta_rate;
    for (int c = 0; c < 4; ++c) hs_.swing_corner_height_m[c] = st.swing_corner_heights_m[c];
    tau_cmd_ = *tau;
    // The drives' friction in the commanded direction (a failed law may leave no q̈: none then).
    if (qdd->size() == qd.size() && tau_cmd_.size() == qd.size())
        tau_cmd_ += friction_.step({&qd, qdd});
    hs_.max_torque_ratio = (tau_cmd_.cwiseAbs().array() / torque_limit_.array()).maxCoeff();

    if (status != hzd_state_t::STATUS_OK) {
        // No torques to send: no JOINT_CMD, servo_driver's timeout damps the drives.
        node_.setState("no torques: A singular or invalid state");
        predictor_.reset();
        return publishState(now_us, status);
    }
    // What acts on the robot: the law's Γ within the drives' limits (the friction term added
    // above cancels the drives' friction, which the predictor's model does not have).
    predictor_.sent(tau->cwiseMax(-torque_limit_).cwiseMin(torque_limit_));
    const double h = settings_.prediction_s;
    cmd_.position_rad = toStd(track_in_.q + qd * h + 0.5 * h * h * *qdd);
    cmd_.velocity_rad_s = toStd(qd + *qdd * h);
    cmd_.acceleration_rad_s2 = toStd(*qdd);
    cmd_.feedforward_torque_nm = toStd(tau_cmd_);
    cmd_.utime = now_us;
    cmd_.source_utime = est_.source_utime;
    node_.publish("JOINT_CMD", cmd_);
    node_.setState("ok");
    publishState(now_us, status);
}

std::function<std::unique_ptr<node::Process>(node::Node&)> hzdControlFactory(
    const node::RobotInfo& robot, HzdLaw law, const HzdControlSettings& settings) {
    return [robot, law, settings](node::Node& n) -> std::unique_ptr<node::Process> {
        return std::make_unique<HzdControl>(n, robot, law, settings);
    };
}

}  // namespace stride::walking_control
