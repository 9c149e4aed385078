#include "stride/planning/preview_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::planning {

PreviewMpc::PreviewMpc(const PreviewMpcParams& params, const StepLimits& limits, double omega)
    : params_(params), limits_(limits), omega_(omega) {
    if (!(params_.sample_period_s > 0.0) || params_.horizon_samples < 1)
        throw std::invalid_argument("PreviewMpcParams: sample_period_s > 0, horizon_samples >= 1");
    if (!(omega_ > 0.0)) throw std::invalid_argument("PreviewMpc: omega must be > 0");
}

Eigen::Vector2d PreviewMpc::predictedVelocity(int i) const {
    const int m = static_cast<int>(vel_gain_.cols());
    const Eigen::RowVectorXd g = vel_gain_.row(i - 1);
    return {free_v_(i - 1, 0) + g.dot(last_x_.head(m)), free_v_(i - 1, 1) + g.dot(last_x_.tail(m))};
}

const PreviewMpcResult& PreviewMpc::solve(const PreviewMpcInput& in) {
    const int N = params_.horizon_samples;
    const double Ts = params_.sample_period_s, T = in.step_duration_s, w = omega_;
    PreviewMpcResult& r = result_;
    // The footsteps that start within the horizon: the current swing foot lands at T - t, every
    // later one a fixed T after the previous (Herdt: fixed timing). At least the next landing.
    const double first = std::max(T - in.time_in_step_s, 0.0);
    int m = 1;
    while (first + m * T < N * Ts - 1e-12) ++m;

    // Exact LIPM prediction, affine in the footsteps U (per axis): c = a_c + G_c U, ċ = a_v + G_v
    // U. Over dt on a foot p: c' = c ch + ċ sh/ω + p (1 − ch), ċ' = c ω sh + ċ ch − p ω sh.
    vel_gain_.resize(N, m);
    free_v_.resize(N, 2);
    Eigen::RowVectorXd Gc = Eigen::RowVectorXd::Zero(m), Gv = Eigen::RowVectorXd::Zero(m);
    Eigen::Vector2d ac = in.com_local.com_m, av = in.com_local.com_velocity_m_s;
    int foot = 0;  // 0: the stance foot (origin), j >= 1: U_j
    double now = 0.0;
    const auto advance = [&](double dt) {
        const double ch = std::cosh(w * dt), sh = std::sinh(w * dt);
        const Eigen::RowVectorXd gc = Gc * ch + Gv * (sh / w);
        Gv = Gc * (w * sh) + Gv * ch;
        Gc = gc;
        const Eigen::Vector2d a = ac * ch + av * (sh / w);
        av = ac * (w * sh) + av * ch;
        ac = a;
        if (foot > 0) {
            Gc[foot - 1] += 1.0 - ch;
            Gv[foot - 1] -= w * sh;
        }
    };
    for (int i = 1; i <= N; ++i) {
        const double t_i = i * Ts;
        // Split the sample at the step starts inside it.
        while (foot < m && first + foot * T < t_i - 1e-12) {
            const double start = first + foot * T;
            advance(start - now);
            now = start;
            ++foot;
        }
        advance(t_i - now);
        now = t_i;
        vel_gain_.row(i - 1) = Gv;
        free_v_.row(i - 1) = av.transpose();
    }

    // Nominal step displacements d_j and the bounds on U_j − U_{j−1}: foot j is the swing foot
    // for odd j (the other foot than the stance), the stance foot for even j.
    const bool stance_left = in.stance == common::Side::kLeft;
    Eigen::VectorXd dx(m), dy(m), x_lo(m), x_hi(m), y_lo(m), y_hi(m);
    for (int j = 0; j < m; ++j) {
        // The foot stepped from is the stance foot for j = 0, alternating after that.
        const bool from_left = (j % 2 == 0) == stance_left;
        dx[j] = in.velocity_ref_m_s.x() * T;
        dy[j] = (from_left ? -in.pelvis_width_m : in.pelvis_width_m) + in.velocity_ref_m_s.y() * T;
        x_lo[j] = limits_.step_length_min_m;
        x_hi[j] = limits_.step_length_max_m;
        y_lo[j] = from_left ? -limits_.step_width_max_m : limits_.step_width_min_m;
        y_hi[j] = from_left ? -limits_.step_width_min_m : limits_.step_width_max_m;
    }

    // QP in X = [U_x; U_y]: α Σ_i (a_v,i + G_v,i U − v_ref)² + w_s Σ_j (U_j − U_{j−1} − d_j)².
    if (qp_.numVariables() != 2 * m) {
        qp_.resize(2 * m, 0, 2 * m);
        warm_start_.clear();
    }
    Eigen::MatrixXd D = Eigen::MatrixXd::Identity(m, m);  // (D U)_j = U_j − U_{j−1}, U_0 = 0
    for (int j = 1; j < m; ++j) D(j, j - 1) = -1.0;
    const double a = params_.weight_velocity, ws = params_.weight_step;
    const Eigen::MatrixXd Haxis =
        2.0 * a * vel_gain_.transpose() * vel_gain_ + 2.0 * ws * D.transpose() * D;
    qp_.H.setZero();
    qp_.H.topLeftCorner(m, m) = Haxis;
    qp_.H.bottomRightCorner(m, m) = Haxis;
    const Eigen::VectorXd ex = free_v_.col(0).array() - in.velocity_ref_m_s.x();
    const Eigen::VectorXd ey = free_v_.col(1).array() - in.velocity_ref_m_s.y();
    qp_.g.head(m) = 2.0 * a * vel_gain_.transpose() * ex - 2.0 * ws * D.transpose() * dx;
    qp_.g.tail(m) = 2.0 * a * vel_gain_.transpose() * ey - 2.0 * ws * D.transpose() * dy;
    qp_.A_in.setZero();
    qp_.A_in.topLeftCorner(m, m) = D;
    qp_.A_in.bottomRightCorner(m, m) = D;
    qp_.lb_in << x_lo, y_lo;
    qp_.ub_in << x_hi, y_hi;

    const math::QpStatus st = solver_.solve(qp_, warm_start_, qp_result_);
    r.status = st;
    r.qp_iterations = qp_result_.iterations;
    r.num_variables = 2 * m;
    r.num_inequalities = 2 * m;
    r.footsteps_m.resize(m);
    if (st == math::QpStatus::kOptimal) {
        warm_start_ = qp_result_.active_set;
        last_x_ = qp_result_.x;
        r.objective = qp_result_.objective;
    } else {
        // Only on invalid input (NaN state): the nominal steps.
        warm_start_.clear();
        last_x_.resize(2 * m);
        double x = 0.0, y = 0.0;
        for (int j = 0; j < m; ++j) {
            last_x_[j] = x += dx[j];
            last_x_[m + j] = y += dy[j];
        }
        r.objective = 0.0;
    }
    for (int j = 0; j < m; ++j) r.footsteps_m[j] = {last_x_[j], last_x_[m + j]};
    r.landing_local_m = r.footsteps_m[0];
    return r;
}

}  // namespace stride::planning
