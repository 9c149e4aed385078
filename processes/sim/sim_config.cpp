// sim's configuration: the sim section (SimProcessParams), the robot, the world's parameters.

#include <algorithm>
#include <cmath>

#include "sim_lockstep.hpp"
#include "sim_process.hpp"
#include "stride/common/params.hpp"
#include "stride/node/options.hpp"
#include "stride/sim/initial_motion.hpp"

namespace stride::processes {

void addSimOptions(CLI::App& app, SimCommandLine& cl) {
    app.add_option("--seed", cl.seed, "IMU noise seed");
    app.add_option("--max-time", cl.max_time_s, "exit after this much simulated time (s)");
}

node::ProcessSpec simSpec(const node::ProcessArgs& args, const SimCommandLine& cl) {
    const std::string name = "sim";
    auto cfg = node::loadProcessSection(args, name);
    const auto p = common::readParams<SimProcessParams>(cfg);
    const double physics_hz = p.physics_rate_hz;
    SimSettings s;
    s.max_time_s = cl.max_time_s;
    s.sensor_every_steps =
        std::max(1, static_cast<int>(std::lround(physics_hz / p.sensor_rate_hz)));
    s.truth_every_steps = std::max(1, static_cast<int>(std::lround(physics_hz / p.truth_rate_hz)));
    s.participants =
        cfg.optionalSection("lockstep").get<std::vector<std::string>>("participants", {});
    s.startup_timeout_s = p.lockstep.startup_timeout_s;
    s.lockstep.resend_after_s = p.lockstep.resend_after_s;
    s.lockstep.drop_after_s = p.lockstep.drop_after_s;
    s.max_real_time_factor = p.lockstep.max_real_time_factor;
    common::Config node_cfg = common::Config::fromString("rate_hz: " + std::to_string(physics_hz));
    auto opts = node::nodeOptions(name, args, node_cfg);
    auto robot = sim::loadRobotConfig(args.robot_dir + "/robot.yaml");
    auto wp = sim::worldParamsFromRobotConfig(robot);
    wp.solver.time_step_s = 1.0 / physics_hz;
    wp.solver.substeps = p.solver.substeps;
    wp.solver.solver_iterations = p.solver.iterations;
    wp.solver.contact_erp = p.solver.contact_erp;
    wp.seed = cl.seed;
    // Ground contact: Bullet multiplies the ground's and the link's coefficients.
    wp.contact.ground_friction = p.contact.ground_friction;
    wp.contact.restitution = p.contact.restitution;
    // Ground model at start-up (a scenario's ground event switches it) and the soft ground's
    // spring-damper per contact point (steering paper §6.3).
    wp.contact.ground_model = p.contact.ground_model;
    wp.contact.soft_stiffness_n_m = p.contact.soft.stiffness_n_m;
    wp.contact.soft_damping_n_s_m = p.contact.soft.damping_n_s_m;
    sim::readInitialMotion(cfg.optionalSection("initial_state"), wp);  // a start in motion
    cfg.finish();
    node::saveResolvedConfig(args, name, cfg);
    return {opts, [wp, robot, s](node::Node& n) { return makeSim(n, wp, robot, s); }};
}

}  // namespace stride::processes
