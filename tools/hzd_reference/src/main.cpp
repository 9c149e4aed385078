// stride-hzd-reference: generates the steering paper's periodic reference gait (§3) for a 14-DOF
// biped URDF and writes it for stride::hzd::ReferenceGait. Method: see gait_nlp.hpp.
//   build/bin/stride-hzd-reference --urdf config/robots/adult/robot.urdf
//     --out config/robots/adult/reference_gait.txt
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gait_nlp.hpp"
#include "initial_guess.hpp"
#include "stride/hzd/reference_gait.hpp"

using namespace stride;
using namespace stride::hzd;

int main(int argc, char** argv) {
    CLI::App app{"Periodic reference gait h^d(theta), ZMP^d(theta) of the steering paper (IPOPT)"};
    std::string urdf, out_path, left = "left_", right = "right_", torso_name = "trunk";
    tool::GaitSpec spec;
    std::string warm_start;
    int print_level = 0;
    app.add_option("--urdf", urdf, "robot URDF")->required();
    app.add_option("--out", out_path, "output reference file")->required();
    app.add_option("--left-prefix", left, "prefix of the left leg's joints and foot link");
    app.add_option("--right-prefix", right, "prefix of the right leg's joints and foot link");
    app.add_option("--torso", torso_name, "torso (trunk) link");
    app.add_option("--step-length", spec.step_length_m, "step length (m)");
    app.add_option("--step-width", spec.step_width_m, "lateral distance of the soles (m)");
    std::string robot_yaml;
    app.add_option("--robot-yaml", robot_yaml,
                   "robot.yaml with the sole (foot_size_m, foot_centre_offset_m, "
                   "sole_below_ankle_m); default: robot.yaml beside the URDF");
    app.add_option("--degree", spec.degree, "Bezier degree");
    app.add_option("--duration-min", spec.duration_min_s, "shortest step duration T (s)");
    app.add_option("--duration-max", spec.duration_max_s, "longest step duration T (s)");
    app.add_option("--duration-guess", spec.duration_guess_s, "T of the initial guess (s)");
    app.add_option("--touchdown-max-sink", spec.touchdown_max_sink_m_s,
                   "bound on the swing sole's downward speed at touchdown (m/s; < 0: none)");
    app.add_option(
        "--touchdown-max-rotation", spec.touchdown_max_rotation_rad_s,
        "bound on the swing foot's roll and pitch rates at touchdown (rad/s; < 0: none)");
    app.add_option("--touchdown-min-sink", spec.touchdown_min_sink_m_s,
                   "least downward speed of the swing sole at touchdown (m/s; <= 0: none)");
    app.add_option("--touchdown-max-yaw-rate", spec.touchdown_max_yaw_rate_rad_s,
                   "bound on the swing foot's yaw rate at touchdown (rad/s; < 0: none)");
    app.add_option("--touchdown-max-slip", spec.touchdown_max_slip_m_s,
                   "bound on the swing sole's horizontal speed at touchdown (m/s; < 0: none)");
    app.add_option("--initial", warm_start,
                   "start IPOPT from this reference file's coefficients and T instead of the "
                   "built-in guess (e.g. the committed reference, to add a constraint to it)");
    app.add_option("--max-iterations", spec.max_iterations, "IPOPT iteration limit");
    app.add_option("--print-level", print_level, "IPOPT print level (0-12)");
    CLI11_PARSE(app, argc, argv);

    try {
        const model::RobotModel m = model::RobotModel::fromUrdfFile(urdf);
        if (robot_yaml.empty())
            robot_yaml = std::filesystem::path(urdf).parent_path().append("robot.yaml").string();
        spec.sole = soleOf(robot::loadRobotYaml(robot_yaml).body);
        const BipedRoles roles(m, LegNames::withPrefix(left), LegNames::withPrefix(right));
        const int torso = m.linkIndex(torso_name);
        tool::InitialGuess guess;
        if (warm_start.empty()) {
            guess = tool::makeInitialGuess(m, roles, torso, spec);
            std::printf("initial guess: IK residual %.2e\n", guess.ik_residual);
        } else {
            const ReferenceGait start = ReferenceGait::readFile(warm_start);
            if (start.jointNames() != m.jointNames() || start.degree() != spec.degree)
                throw std::runtime_error("--initial " + warm_start +
                                         ": another joint order or Bezier degree");
            guess.alpha = start.alpha();
            guess.duration_s = start.duration();
            std::printf("initial guess: %s (T %.4f s)\n", warm_start.c_str(), guess.duration_s);
        }
        const tool::GaitProblem problem(m, roles, torso, spec);
        const tool::GaitNlpResult res =
            solveGait(problem, guess.alpha, guess.duration_s, print_level);
        std::printf("IPOPT status %d (%s), objective %.6g, max constraint violation %.2e\n",
                    res.status, res.optimal ? "optimal" : "feasible, optimality not reached",
                    res.objective, res.max_violation);
        {
            // Which constraints hold the solution back (rows as in GaitProblem::evaluate).
            Eigen::VectorXd x, g, xl, xu, gl, gu;
            problem.pack(res.alpha, res.duration_s, x);
            problem.evaluate(x, g);
            problem.bounds(xl, xu, gl, gu);
            for (Eigen::Index i = 0; i < g.size(); ++i) {
                const double v = std::max(gl[i] - g[i], g[i] - gu[i]);
                if (v > 1e-6) {
                    std::printf("  violated row %ld (%s): %.3g not in [%.3g, %.3g]\n",
                                static_cast<long>(i),
                                tool::GaitProblem::rowName(static_cast<int>(i)).c_str(), g[i],
                                gl[i], gu[i]);
                }
            }
        }
        if (!res.converged) {
            std::fprintf(stderr, "stride-hzd-reference: no feasible reference (IPOPT status %d)\n",
                         res.status);
            return 1;
        }
        // ZMP^d(θ) table and the figures of the result.
        const GaitEvaluator& ev = problem.evaluator();
        const int K = 201;
        Eigen::VectorXd th(K);
        Eigen::MatrixXd zmp(2, K);
        double min_margin = 1e9, min_rate = 1e9, min_clear = 1e9, max_tau = 0.0;
        GaitSample smp;
        for (int k = 0; k < K; ++k) {
            ev.sample(res.alpha, res.duration_s, static_cast<double>(k) / (K - 1), smp);
            th[k] = smp.theta;
            zmp.col(k) = smp.zmp;
            min_margin = std::min(min_margin, spec.sole.margin(smp.zmp));
            min_rate = std::min(min_rate, smp.theta_rate);
            if (k > 0 && k < K - 1) min_clear = std::min(min_clear, smp.swing_lowest_corner_m);
            max_tau = std::max(max_tau, smp.tau.cwiseAbs().maxCoeff());
        }
        GaitImpact imp;
        ev.impact(res.alpha, res.duration_s, imp);
        ev.sample(res.alpha, res.duration_s, 1.0, smp);
        const ReferenceGait ref(res.alpha, res.duration_s,
                                roles.roles(stride::common::Side::kLeft).theta_coeff, th, zmp,
                                m.jointNames());
        std::ostringstream hdr;
        hdr << "Generated by stride-hzd-reference (tools/hzd_reference) from " << urdf << "\n"
            << "Method: direct optimisation of Bezier coefficients (degree " << spec.degree
            << ") and step duration with IPOPT,\n"
            << "torque-squared energy objective, impact map and path constraints (gait_nlp.hpp).\n"
            << "IPOPT status " << res.status << (res.optimal ? " (optimal)" : " (feasible)")
            << ", objective " << res.objective << ", max violation " << res.max_violation << "\n"
            << "step length " << spec.step_length_m << " m, width " << spec.step_width_m
            << " m, duration " << res.duration_s << " s, speed "
            << spec.step_length_m / res.duration_s << " m/s\n"
            << "theta " << ref.thetaStart() << " .. " << ref.thetaEnd() << " rad, min theta rate "
            << min_rate << " rad/s\n"
            << "min ZMP margin to the sole edges " << min_margin << " m, min swing clearance "
            << min_clear << " m, max |torque| " << max_tau << " Nm\n"
            << "periodicity residual |qd(0) - E I qd(1)| = " << imp.velocity_residual.norm()
            << " rad/s, impact impulse (" << imp.impact.impulse_ns.transpose() << ") N s\n"
            << "swing sole at touchdown: velocity (" << smp.swing_velocity_m_s.transpose()
            << ") m/s, angular velocity (" << smp.swing_angular_velocity_rad_s.transpose()
            << ") rad/s\n"
            << "options: duration " << spec.duration_min_s << " .. " << spec.duration_max_s
            << " s (guess " << spec.duration_guess_s << "), touchdown sink "
            << spec.touchdown_min_sink_m_s << " .. " << spec.touchdown_max_sink_m_s
            << " m/s, max rotation " << spec.touchdown_max_rotation_rad_s << " rad/s, max yaw rate "
            << spec.touchdown_max_yaw_rate_rad_s << " rad/s, max slip "
            << spec.touchdown_max_slip_m_s << " m/s (< 0: none), initial guess "
            << (warm_start.empty() ? std::string("built-in") : warm_start);
        std::ofstream out(out_path);
        if (!out) throw std::runtime_error("cannot write '" + out_path + "'");
        ref.writeText(out, hdr.str());
        std::printf("%s\nwritten %s\n", hdr.str().c_str(), out_path.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stride-hzd-reference: %s\n", e.what());
        return 1;
    }
}
