#include "stride/hzd/latency_predictor.hpp"

#include <Eigen/Cholesky>

#include "stride/hzd/rk4.hpp"

namespace stride::hzd {

void stanceDynamics(const model::RobotModel& model, int stance_link, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) {
    const Eigen::Vector3d g(0.0, 0.0, -model::kStandardGravity_m_s2);
    const Eigen::VectorXd b =
        model.inverseDynamics(stance_link, q, qd, Eigen::VectorXd::Zero(q.size()), g);
    qdd = model.massMatrix(stance_link, q).ldlt().solve(tau - b);
}

LatencyPredictor::LatencyPredictor(const model::RobotModel& model, const BipedRoles& roles,
                                   const LatencyPredictorParams& params)
    : model_(model), roles_(roles), params_(params) {}

void LatencyPredictor::reset() {
    sent_.clear();
    have_stance_ = false;
    settling_ = false;
}

void LatencyPredictor::sent(const Eigen::VectorXd& tau) {
    if (params_.latency_ticks <= 0 || settling_) return;
    sent_.push_back(tau);
    while (static_cast<int>(sent_.size()) > params_.latency_ticks) sent_.pop_front();
}

const LatencyPredictor::Output& LatencyPredictor::step(const Input& in) {
    if (have_stance_ && in.stance != stance_) sent_.clear();  // an impact inside the horizon
    have_stance_ = true;
    stance_ = in.stance;
    // The impact's torques act on a landing foot, not on the rigid model: none is kept, and the
    // prediction starts latency_ticks after the impact with the torques of single support.
    settling_ = in.time_in_step_s < params_.settle_s;
    if (settling_) sent_.clear();
    out_.q = in.q;
    out_.qd = in.qd;
    out_.predicted = false;
    // Not yet latency_ticks torques of this stance: nothing known to integrate under.
    if (!params_.enabled || settling_ || params_.latency_ticks <= 0 ||
        static_cast<int>(sent_.size()) < params_.latency_ticks)
        return out_;
    const int link = roles_.roles(in.stance).stance_foot_link;
    const double h = params_.tick_s / params_.substeps;
    Eigen::VectorXd& q = out_.q;
    Eigen::VectorXd& v = out_.qd;
    for (const Eigen::VectorXd& tau : sent_) {
        // RK4 under the held torque.
        const auto accel = [&](int, const Eigen::VectorXd& qs, const Eigen::VectorXd& vs, double,
                               Eigen::VectorXd& qdd) {
            stanceDynamics(model_, link, qs, vs, tau, qdd);
            return true;
        };
        for (int s = 0; s < params_.substeps; ++s) rk4Step(q, v, h, accel, stages_, q, v);
    }
    out_.predicted = q.allFinite() && v.allFinite();
    if (!out_.predicted) {
        out_.q = in.q;
        out_.qd = in.qd;
    }
    return out_;
}

}  // namespace stride::hzd
