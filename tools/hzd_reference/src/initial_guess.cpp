#include "initial_guess.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "stride/hzd/reference_gait.hpp"
#include "stride/hzd/swing_ankle.hpp"

namespace stride::hzd::tool {
namespace {

double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

}  // namespace

InitialGuess makeInitialGuess(const model::RobotModel& m, const BipedRoles& roles, int torso,
                              const GaitSpec& spec) {
    const StanceRoles& r = roles.roles(stride::common::Side::kLeft);
    const int n = m.numDofs();
    const double T = spec.duration_guess_s, L = spec.step_length_m, W = spec.step_width_m;
    const double omega = std::sqrt(model::kStandardGravity_m_s2 / spec.hip_height_m);
    const double x_centre = 0.5 * (spec.sole.x_min_m + spec.sole.x_max_m);

    // Start bent: knees by 0.4 rad in the direction their limits allow, hips and ankles
    // compensating (θ and the torso stay upright).
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    for (stride::common::Side s : {stride::common::Side::kLeft, stride::common::Side::kRight}) {
        const StanceRoles& rr = roles.roles(s);
        const model::JointInfo& knee = m.dofJoint(rr.stance_knee);
        const double bend = knee.upper_rad > 0.4 ? 0.4 : -0.4;
        q[rr.stance_knee] = bend;
        const double sk = rr.theta_coeff[rr.stance_knee] > 0 ? 1.0 : -1.0;
        const double sa = rr.theta_coeff[rr.stance_ankle_pitch] > 0 ? 1.0 : -1.0;
        q[rr.stance_ankle_pitch] = -0.5 * bend * sk * sa;
        q[rr.chain[4]] = -0.5 * bend;  // hip pitch, same axis sign as the knee in the fixture
    }

    const int K = 41;
    Eigen::MatrixXd Q(n, K);
    double worst = 0.0;
    for (int k = 0; k < K; ++k) {
        const double s = static_cast<double>(k) / (K - 1), t = s * T;
        // Torso (hip centre) relative to the stance ankle: LIPM paths with ZMP at the sole centre
        // (sagittal) and at the ankle (lateral), periodic by construction.
        const double A = 0.5 * L / std::sinh(0.5 * omega * T);
        const Eigen::Vector3d torso_p(
            x_centre + A * std::sinh(omega * (t - 0.5 * T)),
            -0.5 * W * std::cosh(omega * (t - 0.5 * T)) / std::cosh(0.5 * omega * T),
            spec.hip_height_m);
        const double b = s * s * (3.0 - 2.0 * s);
        const Eigen::Vector3d swing_p(-L + 2.0 * L * b, -W,
                                      spec.clearance_m * 2.5 * std::pow(std::sin(M_PI * s), 2));
        for (int it = 0; it < 100; ++it) {
            const Eigen::Isometry3d Tt = m.linkPose(q, torso, r.stance_foot_link);
            const Eigen::Isometry3d Ts = m.linkPose(q, r.swing_foot_link, r.stance_foot_link);
            Eigen::Matrix<double, 12, 1> e;
            // Torso position of the hip centre = torso frame origin.
            e.segment<3>(0) = torso_p - Tt.translation();
            e.segment<3>(3) = orientationError(Tt.linear(), Eigen::Matrix3d::Identity());
            e.segment<3>(6) = swing_p - Ts.translation();
            e.segment<3>(9) = orientationError(Ts.linear(), Eigen::Matrix3d::Identity());
            worst = it == 99 ? std::max(worst, e.norm()) : worst;
            if (e.norm() < 1e-10) break;
            Eigen::MatrixXd J(12, n);
            J.topRows(6) = m.frameJacobian(q, torso, r.stance_foot_link);
            J.bottomRows(6) = m.frameJacobian(q, r.swing_foot_link, r.stance_foot_link);
            const Eigen::MatrixXd JJt =
                J * J.transpose() + 1e-8 * Eigen::MatrixXd::Identity(12, 12);
            q += J.transpose() * JJt.ldlt().solve(e);
        }
        Q.col(k) = q;
    }

    // Least-squares Bézier fit, then exact position periodicity α_0 = E α_M (eq. 7).
    const int M = spec.degree;
    Eigen::MatrixXd B(K, M + 1);
    for (int k = 0; k < K; ++k) {
        const double s = static_cast<double>(k) / (K - 1);
        for (int j = 0; j <= M; ++j) {
            B(k, j) = binomial(M, j) * std::pow(s, j) * std::pow(1.0 - s, M - j);
        }
    }
    InitialGuess g;
    g.alpha = B.colPivHouseholderQr().solve(Q.transpose()).transpose();
    const Eigen::MatrixXd& E = roles.legExchange();
    const Eigen::VectorXd last = 0.5 * (g.alpha.col(M) + E * g.alpha.col(0));
    g.alpha.col(M) = last;
    g.alpha.col(0) = E * last;
    g.duration_s = T;
    g.ik_residual = worst;
    return g;
}

}  // namespace stride::hzd::tool
