#include "stride/planning/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace stride::planning {

namespace {

constexpr int kDeg = 9;
constexpr int kNumCoeffs = kDeg + 1;
constexpr int kNumEq = 9;  // eq. (17): start, current and end conditions (position, vel, acc)

// B_i^n(σ), i = 0..n (n ≤ 9).
void bernstein(int n, double s, double* out) {
    static constexpr double kBinom[10][10] = {{1},
                                              {1, 1},
                                              {1, 2, 1},
                                              {1, 3, 3, 1},
                                              {1, 4, 6, 4, 1},
                                              {1, 5, 10, 10, 5, 1},
                                              {1, 6, 15, 20, 15, 6, 1},
                                              {1, 7, 21, 35, 35, 21, 7, 1},
                                              {1, 8, 28, 56, 70, 56, 28, 8, 1},
                                              {1, 9, 36, 84, 126, 126, 84, 36, 9, 1}};
    double sp[10], tp[10];
    sp[0] = tp[0] = 1.0;
    for (int i = 1; i <= n; ++i) {
        sp[i] = sp[i - 1] * s;
        tp[i] = tp[i - 1] * (1.0 - s);
    }
    for (int i = 0; i <= n; ++i) out[i] = kBinom[n][i] * sp[i] * tp[n - i];
}

// Rows mapping the Bernstein coefficients to Z(σ), dZ/dσ and d²Z/dσ².
void valueRow(double s, double* row) {
    bernstein(kDeg, s, row);
}
void d1Row(double s, double* row) {
    double b[kDeg];
    bernstein(kDeg - 1, s, b);
    for (int i = 0; i < kNumCoeffs; ++i) {
        const double lo = (i >= 1) ? b[i - 1] : 0.0;
        const double hi = (i <= kDeg - 1) ? b[i] : 0.0;
        row[i] = kDeg * (lo - hi);
    }
}
void d2Row(double s, double* row) {
    double b[kDeg - 1];
    bernstein(kDeg - 2, s, b);
    for (int i = 0; i < kNumCoeffs; ++i) {
        const double a = (i >= 2 && i - 2 <= kDeg - 2) ? b[i - 2] : 0.0;
        const double m = (i >= 1 && i - 1 <= kDeg - 2) ? b[i - 1] : 0.0;
        const double c = (i <= kDeg - 2) ? b[i] : 0.0;
        row[i] = kDeg * (kDeg - 1) * (a - 2.0 * m + c);
    }
}
double dotRow(const double* row, const std::array<double, 10>& beta) {
    double v = 0.0;
    for (int i = 0; i < kNumCoeffs; ++i) v += row[i] * beta[static_cast<std::size_t>(i)];
    return v;
}

}  // namespace

// ---- quintic ------------------------------------------------------------------------------------

QuinticSegment QuinticSegment::fromBoundary(double t0, double p0, double v0, double a0, double t1,
                                            double p1, double v1, double a1) {
    QuinticSegment q;
    q.t0_ = t0;
    q.duration_ = std::max(t1 - t0, 1e-9);
    const double D = q.duration_;
    auto& c = q.c_;
    c[0] = p0;
    c[1] = v0 * D;
    c[2] = 0.5 * a0 * D * D;
    const double h = p1 - c[0] - c[1] - c[2];
    const double e1 = v1 * D - c[1] - 2.0 * c[2];
    const double e2 = a1 * D * D - 2.0 * c[2];
    c[3] = 10.0 * h - 4.0 * e1 + 0.5 * e2;
    c[4] = -15.0 * h + 7.0 * e1 - e2;
    c[5] = 6.0 * h - 3.0 * e1 + 0.5 * e2;
    return q;
}

double QuinticSegment::position(double t) const {
    const double s = (t - t0_) / duration_;
    return c_[0] + s * (c_[1] + s * (c_[2] + s * (c_[3] + s * (c_[4] + s * c_[5]))));
}

double QuinticSegment::velocity(double t) const {
    const double s = (t - t0_) / duration_;
    return (c_[1] + s * (2 * c_[2] + s * (3 * c_[3] + s * (4 * c_[4] + s * 5 * c_[5])))) /
           duration_;
}

double QuinticSegment::acceleration(double t) const {
    const double s = (t - t0_) / duration_;
    return (2 * c_[2] + s * (6 * c_[3] + s * (12 * c_[4] + s * 20 * c_[5]))) /
           (duration_ * duration_);
}

// ---- vertical QP (eq. 17) -----------------------------------------------------------------------

const char* toString(SwingHeightStatus s) {
    switch (s) {
        case SwingHeightStatus::kOptimal:
            return "optimal";
        case SwingHeightStatus::kStartConditionsDropped:
            return "start_conditions_dropped";
        case SwingHeightStatus::kBoundsDropped:
            return "bounds_dropped";
        case SwingHeightStatus::kFailed:
            return "failed";
    }
    return "unknown";
}

VerticalSwingQp::VerticalSwingQp(const SwingParams& params) : params_(params) {
    const int samples = std::max(params_.height_samples, 0);
    qp_.resize(kNumCoeffs, kNumEq, samples + kSwingExtraRows);
    qp_.lb.resize(0);
    qp_.ub.resize(0);
    // Constant cost: w_apex (Z(½) − Z_des)² + w_acc ∫₀¹ Z''(σ)² dσ + ε ‖β‖² (½xᵀHx + gᵀx form).
    double mid[kNumCoeffs];
    valueRow(0.5, mid);
    Eigen::Map<const Eigen::Matrix<double, kNumCoeffs, 1>> phi(mid);
    Eigen::Matrix<double, kNumCoeffs, kNumCoeffs> Q =
        Eigen::Matrix<double, kNumCoeffs, kNumCoeffs>::Zero();
    // 8-point Gauss–Legendre, exact for the degree-14 integrand.
    static constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                     0.9602898564975363};
    static constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};
    for (int k = 0; k < 4; ++k) {
        for (double sign : {-1.0, 1.0}) {
            double row[kNumCoeffs];
            d2Row(0.5 * (1.0 + sign * kX[k]), row);
            Eigen::Map<const Eigen::Matrix<double, kNumCoeffs, 1>> v(row);
            Q += 0.5 * kW[k] * v * v.transpose();
        }
    }
    qp_.H = 2.0 * (params_.weight_apex * phi * phi.transpose() + params_.weight_acceleration * Q);
    qp_.H.diagonal().array() += 2.0 * params_.weight_regularisation;
    qp_.H = 0.5 * (qp_.H + qp_.H.transpose()).eval();
    qp_.g = -2.0 * params_.weight_apex * params_.apex_height_m * phi;
    result_.active_set.reserve(kNumCoeffs);
}

bool VerticalSwingQp::solveOnce(bool with_start_conditions, bool with_bounds) {
    if (!with_start_conditions) {
        qp_.A_eq.topRows(3).setZero();
    } else {
        double row[kNumCoeffs];
        valueRow(0.0, row);
        for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(0, i) = row[i];
        d1Row(0.0, row);
        for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(1, i) = row[i];
        d2Row(0.0, row);
        for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(2, i) = row[i];
    }
    const int samples = std::max(params_.height_samples, 0);
    const int rows = static_cast<int>(qp_.A_in.rows());
    for (int j = 0; j < rows; ++j) {
        if (j < samples && with_bounds) {
            const double s = s_prev_ + (1.0 - s_prev_) * (j + 1.0) / (samples + 1.0);
            double row[kNumCoeffs];
            valueRow(s, row);
            for (int i = 0; i < kNumCoeffs; ++i) qp_.A_in(j, i) = row[i];
            qp_.lb_in[j] = 0.0;
            qp_.ub_in[j] = params_.max_height_m;
        } else {
            qp_.A_in.row(j).setZero();
            qp_.lb_in[j] = -math::kQpInfinity;
            qp_.ub_in[j] = math::kQpInfinity;
        }
    }
    // Cutting planes: the samples leave Z free between them, so after each solve the extrema of Z
    // on the remaining swing are located (sign changes of Ż on a grid, refined by bisection) and
    // those outside [0, Z_max] are added as constraints.
    int extra = 0;
    for (int round = 0; round <= kSwingExtraRows; ++round) {
        if (solver_.solve(qp_, result_) != math::QpStatus::kOptimal) return false;
        for (int i = 0; i < kNumCoeffs; ++i) beta_[static_cast<std::size_t>(i)] = result_.x[i];
        if (!with_bounds || extra >= kSwingExtraRows) return true;
        bool added = false;
        const int checks = std::max(params_.height_check_samples, 2);
        double row[kNumCoeffs];
        const auto dz = [&](double s) {
            d1Row(s, row);
            return dotRow(row, beta_);
        };
        double s_a = s_prev_, d_a = dz(s_a);
        for (int c = 1; c <= checks && extra < kSwingExtraRows; ++c) {
            const double s_b = s_prev_ + (1.0 - s_prev_) * c / checks;
            const double d_b = dz(s_b);
            if ((d_a > 0.0) != (d_b > 0.0)) {
                double lo = s_a, hi = s_b, d_lo = d_a;
                for (int it = 0; it < 40; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    const double d_mid = dz(mid);
                    if ((d_mid > 0.0) == (d_lo > 0.0)) {
                        lo = mid;
                        d_lo = d_mid;
                    } else {
                        hi = mid;
                    }
                }
                const double s_ext = 0.5 * (lo + hi);
                valueRow(s_ext, row);
                const double z = dotRow(row, beta_);
                if (s_ext < 1.0 - 1e-9 &&
                    (z < -params_.height_check_tolerance_m ||
                     z > params_.max_height_m + params_.height_check_tolerance_m)) {
                    const int j = samples + extra++;
                    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_in(j, i) = row[i];
                    qp_.lb_in[j] = 0.0;
                    qp_.ub_in[j] = params_.max_height_m;
                    added = true;
                }
            }
            s_a = s_b;
            d_a = d_b;
        }
        if (!added) return true;
    }
    return true;
}

SwingHeightStatus VerticalSwingQp::solve(double t_prev_s, double z, double zd, double zdd,
                                         double step_duration_s) {
    const double T = step_duration_s;
    if (!(T > 0.0) || !std::isfinite(t_prev_s) || !std::isfinite(z) || !std::isfinite(zd) ||
        !std::isfinite(zdd) || t_prev_s >= T) {
        beta_.fill(0.0);
        duration_ = T > 0.0 ? T : 1.0;
        return SwingHeightStatus::kFailed;
    }
    duration_ = T;
    s_prev_ = std::clamp(t_prev_s / T, 0.0, 1.0);
    // Current and end conditions, with time derivatives scaled to σ.
    double row[kNumCoeffs];
    valueRow(s_prev_, row);
    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(3, i) = row[i];
    d1Row(s_prev_, row);
    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(4, i) = row[i];
    d2Row(s_prev_, row);
    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(5, i) = row[i];
    valueRow(1.0, row);
    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(6, i) = row[i];
    d1Row(1.0, row);
    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(7, i) = row[i];
    d2Row(1.0, row);
    for (int i = 0; i < kNumCoeffs; ++i) qp_.A_eq(8, i) = row[i];
    qp_.b_eq.setZero();
    qp_.b_eq[3] = z;
    qp_.b_eq[4] = zd * T;
    qp_.b_eq[5] = zdd * T * T;

    if (solveOnce(true, true)) return SwingHeightStatus::kOptimal;
    if (solveOnce(false, true)) return SwingHeightStatus::kStartConditionsDropped;
    if (solveOnce(true, false)) return SwingHeightStatus::kBoundsDropped;
    beta_.fill(0.0);
    return SwingHeightStatus::kFailed;
}

double VerticalSwingQp::position(double t_s) const {
    double row[kNumCoeffs];
    valueRow(std::clamp(t_s / duration_, 0.0, 1.0), row);
    return dotRow(row, beta_);
}

double VerticalSwingQp::velocity(double t_s) const {
    double row[kNumCoeffs];
    d1Row(std::clamp(t_s / duration_, 0.0, 1.0), row);
    return dotRow(row, beta_) / duration_;
}

double VerticalSwingQp::acceleration(double t_s) const {
    double row[kNumCoeffs];
    d2Row(std::clamp(t_s / duration_, 0.0, 1.0), row);
    return dotRow(row, beta_) / (duration_ * duration_);
}

// ---- swing trajectory ---------------------------------------------------------------------------

SwingTrajectory::SwingTrajectory(const SwingParams& params) : params_(params), vertical_(params) {}

void SwingTrajectory::start(const Eigen::Vector3d& liftoff_m) {
    state_ = SwingState{};
    state_.position_m = liftoff_m;
    t_prev_ = 0.0;
    height_status_ = SwingHeightStatus::kOptimal;
}

const SwingState& SwingTrajectory::update(double t_now_s, const Eigen::Vector2d& target_m,
                                          double step_duration_s) {
    const double T = step_duration_s;
    if (!(T > t_prev_ + 1e-9) || t_now_s >= T) {
        // At (or past) touchdown: the foot is on the target.
        state_.position_m = Eigen::Vector3d(target_m.x(), target_m.y(), 0.0);
        state_.velocity_m_s.setZero();
        state_.acceleration_m_s2.setZero();
        t_prev_ = t_now_s;
        return state_;
    }
    const SwingState prev = state_;
    seg_x_ = QuinticSegment::fromBoundary(t_prev_, prev.position_m.x(), prev.velocity_m_s.x(),
                                          prev.acceleration_m_s2.x(), T, target_m.x());
    seg_y_ = QuinticSegment::fromBoundary(t_prev_, prev.position_m.y(), prev.velocity_m_s.y(),
                                          prev.acceleration_m_s2.y(), T, target_m.y());
    height_status_ = vertical_.solve(t_prev_, prev.position_m.z(), prev.velocity_m_s.z(),
                                     prev.acceleration_m_s2.z(), T);
    state_.position_m = Eigen::Vector3d(seg_x_.position(t_now_s), seg_y_.position(t_now_s),
                                        vertical_.position(t_now_s));
    state_.velocity_m_s = Eigen::Vector3d(seg_x_.velocity(t_now_s), seg_y_.velocity(t_now_s),
                                          vertical_.velocity(t_now_s));
    state_.acceleration_m_s2 =
        Eigen::Vector3d(seg_x_.acceleration(t_now_s), seg_y_.acceleration(t_now_s),
                        vertical_.acceleration(t_now_s));
    t_prev_ = t_now_s;
    return state_;
}

}  // namespace stride::planning
