#include "stride/hzd/hybrid_walker.hpp"

#include "stride/hzd/latency_predictor.hpp"
#include "stride/hzd/rk4.hpp"

#include <algorithm>
#include <cmath>

namespace stride::hzd {

namespace {

// The new stance foot on flat ground: its touchdown pose with the tilt removed and z = 0.
Eigen::Isometry3d onGround(const Eigen::Isometry3d& pose) {
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.linear() = Eigen::AngleAxisd(yawOf(pose), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    g.translation() << pose.translation().x(), pose.translation().y(), 0.0;
    return g;
}

}  // namespace

double yawOf(const Eigen::Isometry3d& pose) {
    return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
}

HybridWalker::HybridWalker(const model::RobotModel& model, const BipedRoles& roles,
                           const ReferenceGait& reference, const SoleGeometry& sole,
                           const HybridWalkerParams& params)
    : model_(model),
      roles_(roles),
      ref_(reference),
      sole_(sole),
      params_(params),
      zmp_(model, sole.height_m),
      impact_(model) {}

void HybridWalker::dynamics(int stance_link, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) const {
    stanceDynamics(model_, stance_link, q, qd, tau, qdd);  // eq. (1)
}

double HybridWalker::swingSoleHeight(const StanceRoles& r, const Eigen::VectorXd& q) const {
    // The mean of the corner heights is the height of the sole's centre: smooth in q (the lowest
    // corner is not), and equal to every corner's for the flat foot the swing ankle law keeps.
    return swingCornerHeights(model_, q, r.swing_foot_link, r.stance_foot_link, sole_).mean();
}

/// One RK4 step of length τ from a tick-start state, the first stage's torque given; the other
/// stages re-evaluate the controller in per-stage mode. Returns false if the controller fails.
struct HybridWalker::Integrator {
    const HybridWalker& w;
    const HybridWalker::Controller& controller;
    int stance_link;
    HybridState st;  // stance and time of the step start of the present sub-step
    Eigen::VectorXd tau2;
    Rk4Stages k;

    bool torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t,
                const Eigen::VectorXd& tau1, Eigen::VectorXd& tau) {
        if (!w.params_.control_per_stage) {
            tau = tau1;
            return true;
        }
        st.q = q;
        st.qd = qd;
        st.time_in_step_s = t;
        st.step_started = false;
        return controller(st, tau);
    }

    bool advance(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double t0,
                 const Eigen::VectorXd& tau1, double h, Eigen::VectorXd& q1, Eigen::VectorXd& v1) {
        // The first stage under the tick's torque, the others under the re-evaluated one.
        const auto accel = [&](int stage, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               double dt, Eigen::VectorXd& qdd) {
            if (stage == 0) {
                w.dynamics(stance_link, q, qd, tau1, qdd);
                return true;
            }
            if (!torque(q, qd, t0 + dt, tau1, tau2)) return false;
            w.dynamics(stance_link, q, qd, tau2, qdd);
            return true;
        };
        return rk4Step(q0, v0, h, accel, k, q1, v1) && q1.allFinite() && v1.allFinite();
    }

    /// The sub-step length τ in (0, h] at which g(state(τ)) = 0, given g(state(0)) < 0 and
    /// g(state(h)) >= 0: regula falsi with the Illinois modification (superlinear, bracketed).
    template <class G>
    bool locate(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double t0,
                const Eigen::VectorXd& tau1, double h, double g0, double gh, const G& g,
                Eigen::VectorXd& q, Eigen::VectorXd& v, double& tau_s) {
        double a = 0.0, b = h, ga = g0, gb = gh;
        int side = 0;
        tau_s = h;
        for (int it = 0; it < 100 && b - a > w.params_.event_tolerance_s; ++it) {
            const double c = (gb - ga) != 0.0 ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
            const double cc = std::clamp(c, a, b);
            if (!advance(q0, v0, t0, tau1, cc, q, v)) return false;
            const double gc = g(q, v);
            if (gc == 0.0) {
                a = b = cc;
                break;
            }
            if (gc < 0.0) {
                a = cc;
                ga = gc;
                if (side == -1) gb *= 0.5;
                side = -1;
            } else {
                b = cc;
                gb = gc;
                if (side == 1) ga *= 0.5;
                side = 1;
            }
        }
        tau_s = b;  // the event has happened at b (g ≥ 0)
        return advance(q0, v0, t0, tau1, tau_s, q, v);
    }
};

std::vector<HybridStepRecord> HybridWalker::run(Eigen::VectorXd q, Eigen::VectorXd qd,
                                                common::Side stance, int steps,
                                                const Controller& controller) const {
    HybridRunOptions opt;
    opt.steps = steps;
    return run(std::move(q), std::move(qd), stance, opt, controller);
}

std::vector<HybridStepRecord> HybridWalker::run(Eigen::VectorXd q, Eigen::VectorXd qd,
                                                common::Side stance,
                                                const HybridRunOptions& options,
                                                const Controller& controller) const {
    std::vector<HybridStepRecord> records;
    const Eigen::MatrixXd& E = roles_.legExchange();
    const double dt = params_.control_period_s;
    const double h = dt / params_.substeps;
    const Eigen::Vector3d g(0.0, 0.0, -model::kStandardGravity_m_s2);
    const double theta_section = thetaSection();
    Eigen::Isometry3d stance_world = options.stance_foot_world;
    Eigen::VectorXd tau, q1, v1, qdd0;
    const int last = options.stop_at_final_section ? options.steps : options.steps - 1;
    for (int step = 0; step <= last; ++step) {
        const StanceRoles& r = roles_.roles(stance);
        HybridStepRecord rec;
        rec.stance = stance;
        rec.stance_foot_world = stance_world;
        Integrator in{*this, controller, r.stance_foot_link, {}, {}, {}};
        in.st.stance = stance;
        const bool final_step = options.stop_at_final_section && step == last;
        const auto recordSection = [&](double t) {
            rec.reached_section = true;
            rec.time_section_s = t;
            rec.q_section = stance == common::Side::kRight ? Eigen::VectorXd(E * q) : q;
            rec.qd_section = stance == common::Side::kRight ? Eigen::VectorXd(E * qd) : qd;
            rec.theta_rate_section = r.theta_coeff.dot(qd);
            rec.swing_foot_world_section =
                stance_world * model_.linkPose(q, r.swing_foot_link, r.stance_foot_link);
            if (options.on_section) options.on_section(rec);
        };
        bool first_eval = !(step == 0 && options.start_mid_step);
        if (step == 0 && options.start_mid_step &&
            std::abs(r.theta_coeff.dot(q) - theta_section) < 1e-12) {
            recordSection(0.0);
        }
        double t = 0.0;
        bool failed = false;
        while (t < params_.max_step_duration_s && !rec.landed && !failed) {
            HybridState& st = in.st;
            st.q = q;
            st.qd = qd;
            st.time_in_step_s = t;
            st.step_started = first_eval;
            first_eval = false;
            if (!controller(st, tau)) {
                failed = rec.controller_failed = true;
                break;
            }
            // Contact quality of this tick (the flat-foot assumption).
            dynamics(r.stance_foot_link, q, qd, tau, qdd0);
            const GroundWrench wr = zmp_.wrench(r.stance_foot_link, q, qd, qdd0, g);
            rec.min_normal_force_n = std::min(rec.min_normal_force_n, wr.force_n.z());
            const Eigen::Vector2d p = zmp_.zmp(wr);
            rec.min_zmp_margin_m =
                std::min(rec.min_zmp_margin_m, std::isfinite(p.x()) ? sole_.margin(p) : -1.0);
            for (int sub = 0; sub < params_.substeps; ++sub) {
                if (!in.advance(q, qd, t, tau, h, q1, v1)) {
                    failed = rec.controller_failed = true;
                    break;
                }
                const double th0 = r.theta_coeff.dot(q), th1 = r.theta_coeff.dot(q1);
                if (!rec.reached_section && th0 < theta_section && th1 >= theta_section) {
                    // Section event: continue from it with a new tick (the event-based
                    // controller's terms change here, §7.2).
                    double ts = h;
                    const auto gs = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd&) {
                        return r.theta_coeff.dot(qq) - theta_section;
                    };
                    if (!in.locate(q, qd, t, tau, h, th0 - theta_section, th1 - theta_section, gs,
                                   q1, v1, ts)) {
                        failed = rec.controller_failed = true;
                        break;
                    }
                    q = q1;
                    qd = v1;
                    t += ts;
                    recordSection(t);
                    break;
                }
                // Touchdown: the swing sole reaches the ground after mid-step.
                if (th1 > ref_.thetaMid()) {
                    const double z1 = swingSoleHeight(r, q1);
                    if (z1 <= 0.0) {
                        const double z0 = swingSoleHeight(r, q);
                        double ts = h;
                        if (z0 > 0.0) {
                            const auto gz = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd&) {
                                return -swingSoleHeight(r, qq);
                            };
                            if (!in.locate(q, qd, t, tau, h, -z0, -z1, gz, q1, v1, ts)) {
                                failed = rec.controller_failed = true;
                                break;
                            }
                        }
                        q = q1;
                        qd = v1;
                        t += ts;
                        rec.landed = true;
                        break;
                    }
                }
                q = q1;
                qd = v1;
                t += h;
            }
            if (final_step && rec.reached_section) break;
        }
        if (final_step && rec.reached_section) {
            records.push_back(rec);
            return records;
        }
        if (!rec.landed) {
            records.push_back(rec);
            return records;
        }
        rec.duration_s = t;
        rec.q_minus = q;
        rec.qd_minus = qd;
        rec.touchdown_foot_world =
            onGround(stance_world * model_.linkPose(q, r.swing_foot_link, r.stance_foot_link));
        records.push_back(rec);
        ImpactResult imp;
        impact_.compute(q, qd, r.stance_foot_link, r.swing_foot_link, imp);  // eq. (7)
        qd = imp.qd_plus;
        stance_world = rec.touchdown_foot_world;
        stance = common::opposite(stance);
    }
    return records;
}

}  // namespace stride::hzd
