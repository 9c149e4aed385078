#include "stride/hzd/reference_gait.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace stride::hzd {

void bezier(const Eigen::MatrixXd& c, double s, Eigen::VectorXd& value, Eigen::VectorXd& d1,
            Eigen::VectorXd& d2) {
    const int m = static_cast<int>(c.cols()) - 1;
    value.setZero(c.rows());
    d1.setZero(c.rows());
    d2.setZero(c.rows());
    // Power-basis evaluation of each Bernstein term is fine for the low degrees used (≤ 10) and
    // also extrapolates (s outside [0, 1]).
    auto binom = [](int n, int k) {
        double r = 1.0;
        for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
        return r;
    };
    auto bern = [&](int n, int k, double x) {
        if (k < 0 || k > n) return 0.0;
        return binom(n, k) * std::pow(x, k) * std::pow(1.0 - x, n - k);
    };
    for (int k = 0; k <= m; ++k) {
        value += bern(m, k, s) * c.col(k);
        if (m >= 1) d1 += m * (bern(m - 1, k - 1, s) - bern(m - 1, k, s)) * c.col(k);
        if (m >= 2) {
            d2 += m * (m - 1) *
                  (bern(m - 2, k - 2, s) - 2.0 * bern(m - 2, k - 1, s) + bern(m - 2, k, s)) *
                  c.col(k);
        }
    }
}

ReferenceGait::ReferenceGait(Eigen::MatrixXd alpha, double duration_s, Eigen::VectorXd theta_coeff,
                             Eigen::VectorXd zmp_theta, Eigen::MatrixXd zmp_xy,
                             std::vector<std::string> joint_names)
    : alpha_(std::move(alpha)),
      duration_s_(duration_s),
      theta_coeff_(std::move(theta_coeff)),
      zmp_theta_(std::move(zmp_theta)),
      zmp_xy_(std::move(zmp_xy)),
      joint_names_(std::move(joint_names)) {
    init();
}

void ReferenceGait::init() {
    if (alpha_.cols() < 3 || theta_coeff_.size() != alpha_.rows() || !(duration_s_ > 0.0) ||
        zmp_xy_.rows() != 2 || zmp_xy_.cols() != zmp_theta_.size() || zmp_theta_.size() < 2 ||
        static_cast<Eigen::Index>(joint_names_.size()) != alpha_.rows()) {
        throw std::invalid_argument("ReferenceGait: inconsistent sizes");
    }
    theta_i_ = theta_coeff_.dot(alpha_.col(0));
    theta_f_ = theta_coeff_.dot(alpha_.col(alpha_.cols() - 1));
    if (!(theta_f_ > theta_i_)) throw std::invalid_argument("ReferenceGait: θ_f ≤ θ_i");
    for (Eigen::Index k = 1; k < zmp_theta_.size(); ++k) {
        if (!(zmp_theta_[k] > zmp_theta_[k - 1])) {
            throw std::invalid_argument("ReferenceGait: ZMP table θ not increasing");
        }
    }
}

void ReferenceGait::atPhase(double s, TimeSample& out) const {
    bezier(alpha_, s, out.q, out.qd, out.qdd);
    out.qd /= duration_s_;
    out.qdd /= duration_s_ * duration_s_;
}

double ReferenceGait::phaseOf(double theta) const {
    double s = (theta - theta_i_) / (theta_f_ - theta_i_);
    for (int it = 0; it < 30; ++it) {
        bezier(alpha_, s, tmp_.q, tmp_.qd, tmp_.qdd);
        const double f = theta_coeff_.dot(tmp_.q) - theta;
        const double df = theta_coeff_.dot(tmp_.qd);
        if (!(df > 1e-9)) break;  // outside the monotone range: keep the last estimate
        const double step = std::clamp(f / df, -0.25, 0.25);
        s -= step;
        if (std::abs(step) < 1e-13) break;
    }
    return s;
}

Eigen::Vector2d ReferenceGait::zmpAt(double theta) const {
    const Eigen::Index k = zmp_theta_.size();
    if (theta <= zmp_theta_[0]) return zmp_xy_.col(0);
    if (theta >= zmp_theta_[k - 1]) return zmp_xy_.col(k - 1);
    const auto it = std::upper_bound(zmp_theta_.data(), zmp_theta_.data() + k, theta);
    const Eigen::Index j = it - zmp_theta_.data();
    const double w = (theta - zmp_theta_[j - 1]) / (zmp_theta_[j] - zmp_theta_[j - 1]);
    return (1.0 - w) * zmp_xy_.col(j - 1) + w * zmp_xy_.col(j);
}

void ReferenceGait::atTheta(double theta, common::Side stance, const Eigen::MatrixXd& E,
                            ReferenceSample& out) const {
    out.s = phaseOf(theta);
    bezier(alpha_, out.s, tmp_.q, tmp_.qd, tmp_.qdd);
    const double ts = theta_coeff_.dot(tmp_.qd), tss = theta_coeff_.dot(tmp_.qdd);
    out.h = tmp_.q;
    out.dh = tmp_.qd / ts;
    out.ddh = (tmp_.qdd - out.dh * tss) / (ts * ts);
    out.theta_rate_nom = ts / duration_s_;
    out.zmp = zmpAt(theta);
    if (stance == common::Side::kRight) {
        out.h = E * out.h;
        out.dh = E * out.dh;
        out.ddh = E * out.ddh;
        out.zmp.y() = -out.zmp.y();
    }
}

// ---- text format ----------------------------------------------------------------------------

void ReferenceGait::writeText(std::ostream& out, const std::string& header_comment) const {
    out << "# stride hzd reference gait, format 1 (read by stride::hzd::ReferenceGait)\n";
    std::istringstream hc(header_comment);
    for (std::string line; std::getline(hc, line);) out << "# " << line << "\n";
    out << std::setprecision(17);
    out << "dofs " << numDofs() << "\ndegree " << degree() << "\nduration_s " << duration_s_
        << "\n";
    out << "# joint  theta_coeff  Bezier coefficients alpha_0..alpha_M (rad), left stance\n";
    for (int i = 0; i < numDofs(); ++i) {
        out << "joint " << joint_names_[static_cast<size_t>(i)] << " " << theta_coeff_[i];
        for (int k = 0; k <= degree(); ++k) out << " " << alpha_(i, k);
        out << "\n";
    }
    out << "# theta (rad)  ZMP^d x, y (m, stance foot frame)\nzmp_samples " << zmp_theta_.size()
        << "\n";
    for (Eigen::Index k = 0; k < zmp_theta_.size(); ++k) {
        out << "zmp " << zmp_theta_[k] << " " << zmp_xy_(0, k) << " " << zmp_xy_(1, k) << "\n";
    }
}

ReferenceGait ReferenceGait::readText(std::istream& in, const std::string& src) {
    int dofs = -1, degree = -1, zmp_n = -1;
    double duration = -1.0;
    std::vector<std::string> names;
    std::vector<double> coeff;
    std::vector<std::vector<double>> alpha_rows;
    std::vector<double> zt, zx, zy;
    int line_no = 0;
    auto fail = [&](const std::string& what) {
        throw std::runtime_error("ReferenceGait: " + src + ":" + std::to_string(line_no) + ": " +
                                 what);
    };
    for (std::string line; std::getline(in, line);) {
        ++line_no;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        std::istringstream ls(line);
        std::string key;
        if (!(ls >> key)) continue;
        if (key == "dofs") {
            if (!(ls >> dofs) || dofs <= 0 || dofs > 64) fail("bad dofs");
        } else if (key == "degree") {
            if (!(ls >> degree) || degree < 2 || degree > 20) fail("bad degree");
        } else if (key == "duration_s") {
            if (!(ls >> duration) || !(duration > 0.0) || !std::isfinite(duration)) {
                fail("bad duration_s");
            }
        } else if (key == "joint") {
            if (degree < 2) fail("joint before degree");
            std::string name;
            double c = 0.0;
            if (!(ls >> name >> c)) fail("bad joint line");
            std::vector<double> row(static_cast<size_t>(degree + 1));
            for (double& v : row) {
                if (!(ls >> v) || !std::isfinite(v)) fail("bad Bezier coefficient");
            }
            names.push_back(name);
            coeff.push_back(c);
            alpha_rows.push_back(row);
        } else if (key == "zmp_samples") {
            if (!(ls >> zmp_n) || zmp_n < 2 || zmp_n > 100000) fail("bad zmp_samples");
        } else if (key == "zmp") {
            double t = 0, x = 0, y = 0;
            if (!(ls >> t >> x >> y) || !std::isfinite(t + x + y)) fail("bad zmp line");
            zt.push_back(t);
            zx.push_back(x);
            zy.push_back(y);
        } else {
            fail("unknown key '" + key + "'");
        }
    }
    if (dofs < 0 || degree < 0 || duration < 0 || zmp_n < 0) {
        fail("missing dofs, degree, duration_s or zmp_samples");
    }
    if (static_cast<int>(names.size()) != dofs)
        fail("expected " + std::to_string(dofs) + " joints");
    if (static_cast<int>(zt.size()) != zmp_n) fail("expected " + std::to_string(zmp_n) + " zmp");
    Eigen::MatrixXd alpha(dofs, degree + 1);
    Eigen::VectorXd c(dofs);
    for (int i = 0; i < dofs; ++i) {
        c[i] = coeff[static_cast<size_t>(i)];
        for (int k = 0; k <= degree; ++k) {
            alpha(i, k) = alpha_rows[static_cast<size_t>(i)][static_cast<size_t>(k)];
        }
    }
    Eigen::VectorXd theta(zmp_n);
    Eigen::MatrixXd xy(2, zmp_n);
    for (int k = 0; k < zmp_n; ++k) {
        theta[k] = zt[static_cast<size_t>(k)];
        xy(0, k) = zx[static_cast<size_t>(k)];
        xy(1, k) = zy[static_cast<size_t>(k)];
    }
    try {
        return ReferenceGait(alpha, duration, c, theta, xy, names);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error("ReferenceGait: " + src + ": " + e.what());
    }
}

ReferenceGait ReferenceGait::readFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("ReferenceGait: cannot open '" + path + "'");
    return readText(in, path);
}

}  // namespace stride::hzd
