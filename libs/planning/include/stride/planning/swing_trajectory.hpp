// Online swing-foot trajectories, §III of the step-timing paper: horizontal 5th-order polynomials
// (eq. 15–16) and a vertical 9th-order polynomial from the QP of eq. (17), both regenerated every
// control cycle from the previous cycle's desired state to the adapted landing point and time.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "stride/math/qp.hpp"

namespace stride::planning {

/// p(t) = Σ c_i σ^i, σ = (t − t0)/duration ∈ [0, 1], i = 0..5.
class QuinticSegment {
  public:
    /// Boundary conditions of eq. (15): (p0, v0, a0) at t0 and (p1, v1, a1) at t1 > t0.
    static QuinticSegment fromBoundary(double t0, double p0, double v0, double a0, double t1,
                                       double p1, double v1 = 0.0, double a1 = 0.0);
    double position(double t) const;
    double velocity(double t) const;
    double acceleration(double t) const;
    double startTime() const { return t0_; }
    double duration() const { return duration_; }

  private:
    std::array<double, 6> c_{};
    double t0_ = 0.0;
    double duration_ = 1.0;
};

struct SwingParams {
    bool enabled = true;          ///< false: no swing trajectory (LIPM studies)
    double apex_height_m = 0.10;  ///< Z_des, wanted at T/2 (eq. 17)
    double max_height_m = 0.15;   ///< Z_max of eq. (17)
    /// Sampled 0 ≤ Z ≤ Z_max constraints, evenly spread over the remaining swing (t_{k−1}, T).
    int height_samples = 16;
    /// After the solve the extrema of Z on (t_{k−1}, T) are located (grid of this many points,
    /// refined by bisection on Ż); extrema outside the bounds by more than
    /// height_check_tolerance_m become constraints and the QP is solved again (cutting planes,
    /// at most kSwingExtraRows in total).
    int height_check_samples = 32;
    double height_check_tolerance_m = 1e-7;
    double weight_apex = 1.0;             ///< on (Z(T/2) − Z_des)², 1/m²
    double weight_acceleration = 1e-5;    ///< on ∫ (d²Z/dσ²)² dσ over the step (smoothness)
    double weight_regularisation = 1e-9;  ///< on the coefficients, keeps H positive definite

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled, "plan a swing foot trajectory (eq. 15-17)");
        v.param("apex_height_m", apex_height_m, {0.0, 1.0}, "m", "Z_des, wanted at T/2");
        v.param("max_height_m", max_height_m, {0.0, 1.0}, "m", "Z_max of eq. (17)");
        v.param("height_samples", height_samples, {1, 64}, "", "sampled 0 <= Z <= Z_max rows");
        v.param("weight_apex", weight_apex, {0.0, 1e9}, "1/m^2", "on (Z(T/2) - Z_des)^2");
        v.param("weight_acceleration", weight_acceleration, {0.0, 1e9}, "",
                "on the integral of (d^2 Z / d sigma^2)^2 (smoothness)");
    }
};

inline constexpr int kSwingExtraRows = 12;

/// How the last vertical trajectory was obtained.
enum class SwingHeightStatus : std::uint8_t {
    kOptimal,                 ///< eq. (17) as written
    kStartConditionsDropped,  ///< Z(0)=Ż(0)=Z̈(0)=0 (already in the past) dropped to stay feasible
    kBoundsDropped,  ///< 0 ≤ Z ≤ Z_max could not be met from the current state; dropped
    kFailed,         ///< no QP solution (invalid input): straight descent used instead
};
const char* toString(SwingHeightStatus s);

/// Vertical swing polynomial of degree 9 (eq. 17). Represented in the Bernstein basis of
/// normalised time σ = t/T (better conditioned than monomials; the same polynomial space).
class VerticalSwingQp {
  public:
    explicit VerticalSwingQp(const SwingParams& params);

    /// Plan over [0, T] given the desired state (z, ż, z̈) at step time t_prev ∈ [0, T).
    SwingHeightStatus solve(double t_prev_s, double z, double zd, double zdd,
                            double step_duration_s);
    double position(double t_s) const;
    double velocity(double t_s) const;
    double acceleration(double t_s) const;
    const std::array<double, 10>& bernsteinCoefficients() const { return beta_; }
    int lastIterations() const { return result_.iterations; }
    const math::QpProblem& problem() const { return qp_; }

  private:
    bool solveOnce(bool with_start_conditions, bool with_bounds);
    SwingParams params_;
    math::QpProblem qp_;
    math::DenseQpSolver solver_;
    math::QpResult result_;
    std::array<double, 10> beta_{};
    double duration_ = 1.0;
    double s_prev_ = 0.0;
};

struct SwingState {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();
};

/// Swing foot of one step. Times are step times (0 at lift-off = previous touchdown).
class SwingTrajectory {
  public:
    explicit SwingTrajectory(const SwingParams& params = {});

    /// Start a swing at step time 0 from `liftoff` at rest.
    void start(const Eigen::Vector3d& liftoff_m);
    /// One control cycle (eq. 15–17): connect the desired state of the previous cycle to
    /// (target, 0, 0) at step time T, evaluate at t_now. Returns the new desired state.
    const SwingState& update(double t_now_s, const Eigen::Vector2d& target_m,
                             double step_duration_s);

    const SwingState& state() const { return state_; }
    SwingHeightStatus heightStatus() const { return height_status_; }
    const QuinticSegment& segmentX() const { return seg_x_; }
    const QuinticSegment& segmentY() const { return seg_y_; }
    const VerticalSwingQp& vertical() const { return vertical_; }
    double previousTime() const { return t_prev_; }

  private:
    SwingParams params_;
    VerticalSwingQp vertical_;
    QuinticSegment seg_x_, seg_y_;
    SwingState state_;
    double t_prev_ = 0.0;
    SwingHeightStatus height_status_ = SwingHeightStatus::kOptimal;
};

}  // namespace stride::planning
