// The periodic reference h^d(θ), ZMP^d(θ) of the steering paper §3, eq. (8)–(9).
//
// Stored as the one-step time trajectory q^d(t) it comes from (the paper re-parametrises an
// optimal q^d(t) by θ): per joint a Bézier polynomial in s = t/T, with the stance leg the left
// one. h^d(θ) = q^d(s(θ)) with s(θ) the inverse of the monotone θ(s) = c_θ · q^d(s), so
//   ∂h/∂θ = q_s / θ_s,  ∂²h/∂θ² = (q_ss − ∂h/∂θ θ_s,s) / θ_s²
// exactly (no table interpolation of h). ZMP^d(θ) is a table from the generating tool,
// interpolated linearly (it only enters at the acceleration level, eq. 11). The right-stance step
// is the mirror image: h_R = E h_L, ZMP_R = (x, −y).
#pragma once

#include <Eigen/Core>

#include <iosfwd>
#include <string>
#include <vector>

#include "stride/hzd/biped_roles.hpp"

namespace stride::hzd {

/// h, ∂h/∂θ, ∂²h/∂θ² (eq. 9), ZMP^d and the nominal rate θ̇^d at one θ.
struct ReferenceSample {
    Eigen::VectorXd h, dh, ddh;
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
    double s = 0.0;               ///< phase s = t/T of the nominal motion
    double theta_rate_nom = 0.0;  ///< θ̇ of the nominal motion at this θ (rad/s)
};

/// q, q̇, q̈ of the nominal time trajectory at t (s = t/T).
struct TimeSample {
    Eigen::VectorXd q, qd, qdd;
};

class ReferenceGait {
  public:
    ReferenceGait() = default;
    /// `alpha`: n × (M+1) Bézier coefficients (left stance), `duration_s` = T, `theta_coeff` from
    /// BipedRoles (left stance), `zmp_theta` and `zmp_xy` (K and 2 × K) the ZMP^d table.
    ReferenceGait(Eigen::MatrixXd alpha, double duration_s, Eigen::VectorXd theta_coeff,
                  Eigen::VectorXd zmp_theta, Eigen::MatrixXd zmp_xy,
                  std::vector<std::string> joint_names);

    int numDofs() const { return static_cast<int>(alpha_.rows()); }
    int degree() const { return static_cast<int>(alpha_.cols()) - 1; }
    double duration() const { return duration_s_; }
    double thetaStart() const { return theta_i_; }  ///< θ_i
    double thetaEnd() const { return theta_f_; }    ///< θ_f
    /// The Poincaré section θ* = 0.4 θ_i + 0.6 θ_f (§5; also θ_s of u_s, eq. 45).
    double thetaSection() const { return 0.4 * theta_i_ + 0.6 * theta_f_; }
    double thetaMid() const { return 0.5 * (theta_i_ + theta_f_); }
    const Eigen::MatrixXd& alpha() const { return alpha_; }
    const Eigen::VectorXd& thetaCoeff() const { return theta_coeff_; }
    const std::vector<std::string>& jointNames() const { return joint_names_; }
    const Eigen::VectorXd& zmpTheta() const { return zmp_theta_; }
    const Eigen::MatrixXd& zmpTable() const { return zmp_xy_; }

    /// Nominal trajectory at phase s (left stance); s outside [0, 1] extrapolates the polynomials.
    void atPhase(double s, TimeSample& out) const;
    /// Phase s with θ(s) = theta (Newton on the monotone θ(s), extrapolating past the ends).
    double phaseOf(double theta) const;
    /// h^d(θ) etc. for `stance` (right stance mirrored by `E`).
    void atTheta(double theta, common::Side stance, const Eigen::MatrixXd& E,
                 ReferenceSample& out) const;
    /// ZMP^d(θ), left stance (clamped at the table ends).
    Eigen::Vector2d zmpAt(double theta) const;

    /// Plain-text format (comments start with '#'): see writeText. Throws std::runtime_error with
    /// the line number on a malformed file.
    static ReferenceGait readText(std::istream& in, const std::string& source_name);
    static ReferenceGait readFile(const std::string& path);
    void writeText(std::ostream& out, const std::string& header_comment) const;

  private:
    void init();
    Eigen::MatrixXd alpha_;
    double duration_s_ = 1.0;
    Eigen::VectorXd theta_coeff_;
    Eigen::VectorXd zmp_theta_;
    Eigen::MatrixXd zmp_xy_;
    std::vector<std::string> joint_names_;
    double theta_i_ = 0.0, theta_f_ = 0.0;
    mutable TimeSample tmp_;
};

/// Bézier polynomial of degree M = coeffs.cols() − 1 on s: value and first two s-derivatives
/// (row-wise for a matrix of coefficients).
void bezier(const Eigen::MatrixXd& coeffs, double s, Eigen::VectorXd& value, Eigen::VectorXd& d1,
            Eigen::VectorXd& d2);

}  // namespace stride::hzd
