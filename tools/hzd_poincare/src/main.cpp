// stride-hzd-poincare: the restricted Poincaré map of the steering paper (§5) on the rigid model.
//   build/bin/stride-hzd-poincare                       # M1 default: x*, A^z, eigenvalues
//   build/bin/stride-hzd-poincare --m1-zero             # M1 = 0
//   build/bin/stride-hzd-poincare --study               # eigenvalues vs the difference step h
//   build/bin/stride-hzd-poincare --sweep --out-dir /tmp/m1sweep   # Fig. 5: table + plot
//   build/bin/stride-hzd-poincare --yaw                 # §7.2: A^e, F, K, closed-loop eigenvalues
//   build/bin/stride-hzd-poincare --impact-csv T.csv    # Bullet's touchdowns vs eq. (7)
//     (T.csv: stride-logexport LOG --channel SIM_TRUTH --out T.csv)
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "stride/hzd/impact_map.hpp"
#include "stride/hzd/poincare_map.hpp"
#include "stride/hzd/yaw_steering.hpp"

using namespace stride;
using namespace stride::hzd;

namespace {

void printMatrix(const char* name, const Eigen::MatrixXd& A) {
    std::printf("%s =\n", name);
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        std::printf("  [");
        for (Eigen::Index j = 0; j < A.cols(); ++j) std::printf(" %+.6f", A(i, j));
        std::printf(" ]\n");
    }
}

void printEigen(const Eigen::VectorXcd& ev) {
    std::printf("eigenvalues:");
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
        std::printf(" %+.5f%+.5fi (|%.5f|)", ev[i].real(), ev[i].imag(), std::abs(ev[i]));
    }
    std::printf("\n");
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpuSeconds(std::clock_t c0) {
    return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

// A SIM_TRUTH export (stride-logexport): time, contacts and the joint state per row.
struct TruthRow {
    int64_t utime = 0;
    bool contact[2] = {false, false};
    Eigen::VectorXd q, qd;
};

std::vector<TruthRow> readTruthCsv(const std::string& path,
                                   const std::vector<std::string>& joints) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> head;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
    const auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < head.size(); ++i)
            if (head[i] == name) return i;
        throw std::runtime_error(path + ": no column " + name);
    };
    const std::size_t n = joints.size(), c_u = col("utime"), c_c0 = col("contact[0]"),
                      c_c1 = col("contact[1]"), c_name = col("joint_name[0]"),
                      c_q = col("joint_pos_rad[0]"), c_v = col("joint_vel_rad_s[0]");
    std::vector<TruthRow> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
        if (f.size() < c_v + n) continue;
        for (std::size_t j = 0; j < n; ++j)
            if (f[c_name + j] != joints[j])
                throw std::runtime_error(path + ": joint order differs from the reference's");
        TruthRow r;
        r.utime = std::stoll(f[c_u]);
        r.contact[0] = std::stoi(f[c_c0]) != 0;
        r.contact[1] = std::stoi(f[c_c1]) != 0;
        r.q.resize(static_cast<Eigen::Index>(n));
        r.qd.resize(static_cast<Eigen::Index>(n));
        for (std::size_t j = 0; j < n; ++j) {
            r.q[static_cast<Eigen::Index>(j)] = std::stod(f[c_q + j]);
            r.qd[static_cast<Eigen::Index>(j)] = std::stod(f[c_v + j]);
        }
        rows.push_back(std::move(r));
    }
    return rows;
}

// Each touchdown in a Bullet run (a foot's contact after >= 0.1 s in the air, the other foot
// down): the state 1 ms before it through eq. (7) against Bullet's joint rates 1..20 ms after.
void impactCheck(const model::RobotModel& model, const BipedRoles& roles, const ReferenceGait& ref,
                 const std::string& path) {
    const auto rows = readTruthCsv(path, ref.jointNames());
    const ImpactMap impact(model);
    int64_t air_since[2] = {-1, -1};
    for (std::size_t i = 1; i < rows.size(); ++i) {
        for (int f = 0; f < 2; ++f) {
            if (!rows[i - 1].contact[f] && air_since[f] < 0) air_since[f] = rows[i - 1].utime;
            if (rows[i - 1].contact[f]) air_since[f] = -1;
        }
        for (int f = 0; f < 2; ++f) {
            if (!rows[i].contact[f] || air_since[f] < 0 || rows[i].utime - air_since[f] < 100'000 ||
                !rows[i - 1].contact[1 - f])
                continue;
            const common::Side new_side = f == 0 ? common::Side::kLeft : common::Side::kRight;
            const StanceRoles& rn = roles.roles(new_side);
            const StanceRoles& ro = roles.roles(common::opposite(new_side));
            const TruthRow& pre = rows[i - 1];
            ImpactResult imp;
            impact.compute(pre.q, pre.qd, ro.stance_foot_link, rn.stance_foot_link, imp);
            const double th_pre = ro.theta_coeff.dot(pre.qd);
            const double th7 = rn.theta_coeff.dot(imp.qd_plus);
            std::printf(
                "touchdown %s at %.3f s: before theta_dot %.3f; eq. (7): theta_dot %.3f, q2_dot "
                "%+.3f rad/s\n",
                new_side == common::Side::kLeft ? "left" : "right", rows[i].utime * 1e-6, th_pre,
                th7, imp.qd_plus[rn.q2]);
            for (int k : {1, 3, 5, 10, 20}) {
                if (i + static_cast<std::size_t>(k) >= rows.size()) break;
                const TruthRow& post = rows[i + static_cast<std::size_t>(k)];
                std::printf(
                    "  Bullet +%2d ms: theta_dot %.3f (eq. 7 %+.3f), q2_dot %+.3f (%+.3f), "
                    "max |qdot - qdot+| %.3f rad/s\n",
                    k, rn.theta_coeff.dot(post.qd), rn.theta_coeff.dot(post.qd) - th7,
                    post.qd[rn.q2], post.qd[rn.q2] - imp.qd_plus[rn.q2],
                    (post.qd - imp.qd_plus).cwiseAbs().maxCoeff());
            }
            air_since[f] = -1;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Restricted Poincare map, A^z and the M1 sweep of the steering paper (rigid model)"};
    const std::string dir = std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/";
    std::string urdf = dir + "robot.urdf", ref_path = dir + "reference_gait.txt";
    std::string robot_yaml = dir + "robot.yaml";
    std::string out_dir;
    std::vector<double> m1;
    bool m1_zero = false, study = false, sweep = false, newton = false, yaw = false;
    double from = -8.0, to = 8.0, h = 1e-4;
    int count = 17, component = 0;
    PoincareMapParams pm;
    app.add_option("--urdf", urdf, "robot URDF");
    app.add_option("--robot-yaml", robot_yaml,
                   "robot.yaml (the sole: foot_size_m, foot_centre_offset_m)");
    app.add_option("--reference", ref_path, "reference gait file (stride-hzd-reference)");
    app.add_option("--m1", m1, "the 10 components of M1 (URDF signs; default: the controller's)")
        ->expected(10);
    app.add_flag("--m1-zero", m1_zero, "M1 = 0");
    app.add_option("--h", h, "central-difference step (rad, rad/s)");
    app.add_option("--period", pm.walker.control_period_s, "RK4 step of the rigid model (s)");
    app.add_flag("--newton", newton, "refine x* by Newton (default: A^z at the reference's x)");
    app.add_flag("--study", study, "eigenvalues vs h = 1e-2 .. 1e-7");
    app.add_flag("--yaw", yaw, "yaw steering design (sec. 7.2): A^e, F, K (r = 5), eigenvalues");
    std::string impact_csv;
    app.add_option("--impact-csv", impact_csv,
                   "SIM_TRUTH CSV of a Bullet run: its touchdowns against eq. (7)");
    app.add_flag("--sweep", sweep, "Fig. 5: max|lambda| vs each component of M1, others 0");
    app.add_option("--from", from, "sweep start");
    app.add_option("--to", to, "sweep end");
    app.add_option("--count", count, "sweep values per component");
    app.add_option("--component", component, "sweep only this component (1..10; 0: all)")
        ->check(CLI::Range(0, 10));
    app.add_option("--out-dir", out_dir, "where the sweep writes m1_sweep.dat, .gp and .png");
    CLI11_PARSE(app, argc, argv);

    try {
        const model::RobotModel model = model::RobotModel::fromUrdfFile(urdf);
        const BipedRoles roles(model, LegNames::withPrefix("left_"),
                               LegNames::withPrefix("right_"));
        const ReferenceGait ref = ReferenceGait::readFile(ref_path);
        const SoleGeometry sole = soleOf(robot::loadRobotYaml(robot_yaml).body);
        ZmpControllerParams cp;
        if (m1_zero) cp.partial_joint.m1.assign(10, 0.0);
        if (!m1.empty()) std::copy(m1.begin(), m1.end(), cp.partial_joint.m1.begin());

        if (!impact_csv.empty()) {
            impactCheck(model, roles, ref, impact_csv);
            return 0;
        }
        if (sweep) {
            if (out_dir.empty()) out_dir = ".";
            const std::string dat = out_dir + "/m1_sweep.dat";
            std::ofstream f(dat);
            f << "# component value max_abs_lambda status (0 ok)\n";
            std::printf("%-4s %8s %12s  %s\n", "j", "M1(j)", "max|lambda|", "status");
            const int j0 = component > 0 ? component : 1, j1 = component > 0 ? component : 10;
            for (int j = j0; j <= j1; ++j) {
                for (int k = 0; k < count; ++k) {
                    const double v = count > 1 ? from + (to - from) * k / (count - 1) : from;
                    ZmpControllerParams c = cp;
                    c.partial_joint.m1.assign(10, 0.0);
                    c.partial_joint.m1[static_cast<size_t>(j - 1)] = v;
                    const PoincareMap map(model, roles, ref, sole, c, pm);
                    const PoincareJacobian J = map.jacobian(map.referencePoint(), h);
                    std::printf("%-4d %+8.3f %12.5f  %s\n", j, v,
                                J.status == PoincareStatus::kOk ? J.max_abs_eigenvalue : NAN,
                                toString(J.status));
                    std::fflush(stdout);
                    f << j << ' ' << v << ' '
                      << (J.status == PoincareStatus::kOk ? J.max_abs_eigenvalue : NAN) << ' '
                      << static_cast<int>(J.status) << '\n';
                }
                f << "\n\n";  // one gnuplot data block per component
            }
            f.close();
            const std::string gp = out_dir + "/m1_sweep.gp";
            std::ofstream g(gp);
            g << "set terminal pngcairo size 1200,800\nset output '" << out_dir
              << "/m1_sweep.png'\nset logscale y\nset grid\nset key outside right\n"
                 "set xlabel 'M1(j) (URDF signs)'\nset ylabel 'max |lambda(A^z)|'\n"
                 "set title 'Steering paper Fig. 5 on the adult robot: one component of M1 "
                 "swept, the other nine 0'\n"
                 "plot 1 with lines lw 2 lc 'black' title 'stability limit', \\\n";
            for (int j = j0; j <= j1; ++j) {
                g << "  '" << dat << "' index " << (j - j0)
                  << " using 2:3 with linespoints title 'j = " << j << "'"
                  << (j < j1 ? ", \\\n" : "\n");
            }
            g.close();
            std::printf("wrote %s and %s\n", dat.c_str(), gp.c_str());
            const std::string cmd = "gnuplot '" + gp + "'";
            if (std::system(cmd.c_str()) == 0)
                std::printf("plot: %s/m1_sweep.png\n", out_dir.c_str());
            return 0;
        }

        const PoincareMap map(model, roles, ref, sole, cp, pm);
        std::printf("M1 =");
        for (double v : cp.partial_joint.m1) std::printf(" %g", v);
        std::printf("\ntheta* = %.6f rad\n", map.thetaSection());
        Eigen::Vector3d x = map.referencePoint();
        std::printf("reference x = [%+.8f %+.8f %+.8f]\n", x[0], x[1], x[2]);
        auto t0 = std::chrono::steady_clock::now();
        const PoincareStep s = map.step(x);
        const double t_step = seconds(t0);
        if (s.status != PoincareStatus::kOk) {
            std::printf("P^z(x_ref): %s\n", toString(s.status));
            return 1;
        }
        std::printf("P^z(x_ref) - x_ref = [%+.3e %+.3e %+.3e] (one map evaluation %.3f s)\n",
                    s.x_next[0] - x[0], s.x_next[1] - x[1], s.x_next[2] - x[2], t_step);
        if (newton) {
            const PoincareFixedPoint fp = map.fixedPoint(x);
            std::printf("Newton: %s after %d iterations, residual %.2e\n", toString(fp.status),
                        fp.iterations, fp.residual);
            x = fp.x;
            std::printf("x* = [%+.8f %+.8f %+.8f]\n", x[0], x[1], x[2]);
        }
        if (study) {
            std::printf("%8s  %-60s %s\n", "h", "eigenvalues of A^z", "max|lambda|");
            for (double hh : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
                const PoincareJacobian J = map.jacobian(x, hh);
                if (J.status != PoincareStatus::kOk) {
                    std::printf("%8.0e  %s\n", hh, toString(J.status));
                    continue;
                }
                std::ostringstream os;
                for (Eigen::Index i = 0; i < J.eigenvalues.size(); ++i) {
                    char b[64];
                    std::snprintf(b, sizeof b, "%+.5f%+.5fi ", J.eigenvalues[i].real(),
                                  J.eigenvalues[i].imag());
                    os << b;
                }
                std::printf("%8.0e  %-60s %.6f\n", hh, os.str().c_str(), J.max_abs_eigenvalue);
            }
            return 0;
        }
        if (yaw) {
            const PoincareMap smap(model, roles, ref, sole, cp, pm,
                                   steeredClosedLoop(model, roles, ref, sole.height_m, cp));
            const YawSteeringDesign d = designYawSteering(smap, x, YawSteeringParams{});
            if (d.status != PoincareStatus::kOk) {
                std::printf("yaw design: %s\n", toString(d.status));
                return 1;
            }
            printMatrix("A^e (eq. 42)", d.Ae);
            printMatrix("F^T (eq. 46, rows: beta_1..10)", d.F.transpose());
            printMatrix("K (10x4, per-stance map)", d.K);
            std::printf("w* (heading at the left-stance section) = %+.6f rad\n", d.w_star);
            std::printf("eig A^e: ");
            printEigen(d.eig_Ae);
            std::printf("eig (D A^e - D F K), run per step: ");
            printEigen(d.eig_closed);
            std::printf("eig (A^e - F K_paper), eq. (48) form: ");
            printEigen(d.eig_paper);
            return 0;
        }
        t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const PoincareJacobian J = map.jacobian(x, h);
        const double t_jac = seconds(t0), c_jac = cpuSeconds(c0);
        if (J.status != PoincareStatus::kOk) {
            std::printf("A^z: %s\n", toString(J.status));
            return 1;
        }
        printMatrix("A^z", J.A);
        printEigen(J.eigenvalues);
        std::printf(
            "max |lambda| = %.5f (%s); one Jacobian (6 map evaluations): %.2f s wall, %.2f s CPU\n",
            J.max_abs_eigenvalue, J.max_abs_eigenvalue < 1.0 ? "stable" : "unstable", t_jac, c_jac);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "stride-hzd-poincare: %s\n", e.what());
        return 2;
    }
}
