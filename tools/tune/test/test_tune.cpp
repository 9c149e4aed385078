#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "stride/math/lqr.hpp"
#include "stride/math/sysid.hpp"
#include "stride/tune/csv.hpp"
#include "stride/tune/tune.hpp"

using namespace stride;

TEST(Csv, ParsesHeaderQuotesAndEmptyCells) {
    std::istringstream in("log_utime,\"a,b\",c\n1,2.5,\n2,-3e-2,4\n\n");
    const tune::CsvTable t = tune::readCsv(in, "mem");
    ASSERT_EQ(t.columns.size(), 3u);
    EXPECT_EQ(t.columns[1], "a,b");
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_DOUBLE_EQ(t.column("a,b")[1], -0.03);
    EXPECT_TRUE(std::isnan(t.column("c")[0]));
    EXPECT_THROW(t.column("nope"), tune::CsvError);
}

TEST(Csv, ErrorsNameTheLine) {
    std::istringstream bad("t,u\n1,2\n3,x\n");
    try {
        tune::readCsv(bad, "f.csv");
        FAIL();
    } catch (const tune::CsvError& e) {
        EXPECT_NE(std::string(e.what()).find("f.csv:3"), std::string::npos) << e.what();
    }
    std::istringstream cells("t,u\n1,2,3\n");
    EXPECT_THROW(tune::readCsv(cells, "g.csv"), tune::CsvError);
}

TEST(Csv, ReadsOnlyTheRequestedColumns) {
    // A GAIT_STATE export: string cells in other columns do not matter.
    std::istringstream in("utime,controller,u,d\n1,cpg,0.5,1e-3\n2,cpg,0.25,\n");
    const tune::CsvTable t = tune::readCsv(in, "gait.csv", {"utime", "d", "u"});
    ASSERT_EQ(t.columns, (std::vector<std::string>{"utime", "d", "u"}));
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_DOUBLE_EQ(t.column("u")[1], 0.25);
    EXPECT_DOUBLE_EQ(t.column("d")[0], 1e-3);
    EXPECT_TRUE(std::isnan(t.column("d")[1]));
    std::istringstream again("utime,controller,u\n1,cpg,0.5\n");
    try {
        tune::readCsv(again, "gait.csv", {"utime", "fused_dev_rad[1]"});
        FAIL();
    } catch (const tune::CsvError& e) {
        EXPECT_NE(std::string(e.what()).find("fused_dev_rad[1]"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("controller"), std::string::npos) << e.what();
    }
}

TEST(Tune, FitsLoggedDataWithJitterAndMicrosecondTime) {
    // Paper model driven by a multisine, logged with timing jitter in microseconds.
    const math::StateSpace c = math::paperSagittalModel();
    const double dt = 0.005;
    math::MultisineParams mp;
    mp.min_frequency_hz = 0.3;
    mp.max_frequency_hz = 40.0;
    mp.count = 24;
    mp.peak_amplitude = 0.2;
    const math::MultisineExcitation ex(mp);
    const math::StateSpace d = math::discretizeZoh(c, dt);
    std::mt19937 rng(4);
    std::normal_distribution<double> noise(0.0, 0.002);
    std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
    std::ostringstream csv;
    csv << "log_utime,utime,excitation,fused_pitch_dev\n";
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    for (int k = 0; k < 8000; ++k) {
        const double t = dt * k;
        const double u = ex.value(t);
        const double y = (d.C * x)(0, 0);
        // The sample is logged at a slightly jittered time (the value belongs to the nominal
        // instant; jitter only perturbs the timestamps, as logging latency does).
        const long utime = std::lround((t + jitter(rng)) * 1e6) + 1000000000L;
        csv << utime << "," << utime << "," << u << "," << y + noise(rng) << "\n";
        x = d.A * x + d.B * Eigen::VectorXd::Constant(1, u);
    }
    std::istringstream in(csv.str());
    const tune::CsvTable table = tune::readCsv(in, "mem");
    tune::TuneOptions opt;
    opt.time_column = "utime";
    opt.input_column = "excitation";
    opt.output_column = "fused_pitch_dev";
    const tune::TuneResult r = tune::fitAndTune(table, opt);
    EXPECT_NEAR(r.dt_s, dt, 5e-5);
    const Eigen::VectorXcd p = r.tuning.open_loop_poles;
    const double p0 = std::min(std::abs(p(0)), std::abs(p(1)));
    const double p1 = std::max(std::abs(p(0)), std::abs(p(1)));
    // Slow pole: weakly identifiable next to the model's zero at -19.3 rad/s (see test_sysid).
    EXPECT_NEAR(p0, 16.77, 0.2 * 16.77);
    EXPECT_NEAR(p1, 236.3, 0.1 * 236.3);
    EXPECT_NEAR(math::dcGain(r.tuning.model)(0, 0), math::dcGain(c)(0, 0),
                0.03 * math::dcGain(c)(0, 0));
    EXPECT_GT(r.fit.fit_percent, 80.0);
    // LQR closed loop is stable and the PD gains reproduce it (eq. 22 / 24).
    for (Eigen::Index i = 0; i < 2; ++i) {
        EXPECT_LT(r.tuning.lqr.closed_loop_poles(i).real(), 0.0);
    }
    const Eigen::RowVectorXd K = math::pdToStateFeedback(r.tuning.model, r.tuning.pd);
    EXPECT_TRUE(K.isApprox(r.tuning.lqr.K, 1e-8));
    const std::string rep = tune::formatReport(r);
    EXPECT_NE(rep.find("Kp = "), std::string::npos);
    EXPECT_NE(rep.find("poles"), std::string::npos);
}

TEST(Tune, PaperModelTuning) {
    const tune::LqrTuning t =
        tune::tuneModel(math::paperSagittalModel(), Eigen::Vector2d(0.05, 0.05), 0.5);
    // The paper's u has the opposite sign to the gait's corrective activation: positive DC gain.
    EXPECT_GT(math::dcGain(t.model)(0, 0), 0.0);
    EXPECT_LT(t.lqr.residual, 1e-10);
    // The PD gains of eq. (24) put the closed-loop poles where the LQR put them.
    std::vector<double> a, b;
    for (Eigen::Index i = 0; i < 2; ++i) {
        EXPECT_LT(t.lqr.closed_loop_poles(i).real(), 0.0);
        a.push_back(std::abs(t.pd_closed_loop_poles(i)));
        b.push_back(std::abs(t.lqr.closed_loop_poles(i)));
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(a[i], b[i], 1e-6 * b[i]);
}

TEST(Tune, RejectsTooLittleData) {
    std::vector<double> t = {0, 1, 2}, u = {0, 1, 0}, d = {0, 0, 0};
    EXPECT_THROW(tune::fitAndTune(t, u, d, {}), std::invalid_argument);
}
