// stride-lipm-bench: the step-timing paper's LIPM experiments (S6 = Fig. 2–3, S7 = Fig. 4, with
// the preview MPC of its reference [13] as the third controller).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "stride/lipm_bench/report.hpp"
#include "stride/lipm_bench/scenarios.hpp"

namespace lb = stride::lipm_bench;

int main(int argc, char** argv) {
    CLI::App app{"LIPM push-recovery bench: step location + timing adaptation (S6, S7)"};
    std::string out = "lipm_bench_out";
    double rate_hz = 200.0;
    bool no_plots = false;
    app.add_option("--out", out, "output folder for CSV and PNG files (created)");
    app.add_option("--rate-hz", rate_hz, "control / replanning rate [Hz]")
        ->check(CLI::Range(10.0, 10000.0));
    app.add_flag("--no-plots", no_plots, "write CSV only");
    const stride::planning::StepAdaptationParams defaults;
    double w_offset = defaults.weight_offset_x, w_tau = defaults.weight_tau;
    app.add_option("--weight-offset", w_offset, "QP weight α4 = α5 on the DCM offset [1/m²]")
        ->check(CLI::PositiveNumber);
    app.add_option("--weight-tau", w_tau, "QP weight α3 on τ")->check(CLI::PositiveNumber);
    double mpc_weight_step = stride::planning::PreviewMpcParams{}.weight_step;
    app.add_option("--mpc-weight-step", mpc_weight_step,
                   "preview MPC: weight of a step's deviation from the nominal step [1/m²]")
        ->check(CLI::PositiveNumber);
    app.require_subcommand(1);

    auto* s6 = app.add_subcommand(
        "s6", "walk 1 m/s, lateral push at t = 1.4 s; timing adaptation on vs off");
    double s6_force = 325.0;
    s6->add_option("--force", s6_force, "push force to the right [N] (0.1 s)")
        ->check(CLI::Range(0.0, 1e5));

    auto* s7 = app.add_subcommand(
        "s7", "max recoverable push vs direction: adaptation, fixed timing, preview MPC [13]");
    double angle_step = 15.0, tolerance = 1.0;
    s7->add_option("--angle-step", angle_step, "direction step [deg]")
        ->check(CLI::Range(1.0, 90.0));
    s7->add_option("--tolerance", tolerance, "bisection tolerance [N]")
        ->check(CLI::Range(0.01, 100.0));

    auto* all = app.add_subcommand("all", "s6 and s7 with defaults");
    CLI11_PARSE(app, argc, argv);

    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) {
        std::fprintf(stderr, "stride-lipm-bench: cannot create --out folder '%s': %s\n",
                     out.c_str(), ec.message().c_str());
        return 2;
    }
    const bool plots = !no_plots && lb::gnuplotAvailable();
    if (!no_plots && !plots)
        std::fprintf(stderr, "stride-lipm-bench: gnuplot not found, CSV only\n");
    bool ok = true;
    if (s6->parsed() || all->parsed()) {
        lb::LipmSimParams p = lb::s6Params(s6_force, rate_hz);
        p.planner.adaptation.weight_offset_x = p.planner.adaptation.weight_offset_y = w_offset;
        p.planner.adaptation.weight_tau = w_tau;
        const lb::S6Result r = lb::runS6(p);
        std::printf("%s\n", lb::formatS6Steps(r.fixed, "S6 (a) fixed step timing").c_str());
        std::printf(
            "%s\n",
            lb::formatS6Steps(r.adaptive, "S6 (b) step location + timing adaptation").c_str());
        ok &= lb::writeSamplesCsv(r.fixed, out + "/s6_fixed_samples.csv");
        ok &= lb::writeStepsCsv(r.fixed, out + "/s6_fixed_steps.csv");
        ok &= lb::writeSamplesCsv(r.adaptive, out + "/s6_adaptive_samples.csv");
        ok &= lb::writeStepsCsv(r.adaptive, out + "/s6_adaptive_steps.csv");
        if (plots) ok &= lb::plotS6(out);
    }
    if (s7->parsed() || all->parsed()) {
        lb::S7Params p = lb::s7Params(rate_hz);
        p.angle_step_deg = angle_step;
        p.force_tolerance_n = tolerance;
        p.base.planner.adaptation.weight_offset_x = w_offset;
        p.base.planner.adaptation.weight_offset_y = w_offset;
        p.base.planner.adaptation.weight_tau = w_tau;
        p.base.mpc.weight_step = mpc_weight_step;
        const std::vector<lb::S7Row> rows = lb::runS7(p);
        std::printf(
            "S7 max recoverable push (0.1 s, start of a left-stance step, stepping in place)\n%s",
            lb::formatS7Table(rows).c_str());
        // The two QPs per control cycle (solve times: bench_planning, BM_StepQp* and
        // BM_PreviewMpc*).
        lb::LipmSimParams q = p.base;
        q.push.enabled = false;
        q.stepping = lb::Stepping::kPreviewMpc;
        const lb::SimResult m = lb::runLipmWalk(q);
        std::printf(
            "QP per control cycle: step adaptation 5 variables, 2 equalities, 3 two-sided bounds;"
            " preview MPC (%d x %.1f s) up to %d variables, %d two-sided inequalities, %.1f "
            "iterations per solve (warm start)\n",
            p.base.mpc.horizon_samples, p.base.mpc.sample_period_s, m.mpc_max_variables,
            m.mpc_max_inequalities, m.mpc_mean_iterations);
        ok &= lb::writeS7Csv(rows, out + "/s7_max_push.csv");
        if (plots) ok &= lb::plotS7(out);
    }
    std::printf("outputs in %s\n", out.c_str());
    return ok ? 0 : 1;
}
