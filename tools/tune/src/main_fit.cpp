// stride-tune-fit: fit the sagittal model of fused-angle paper §VI to a CSV of (t, u, d) and print
// the model, its poles, the LQR gains and the PD gains.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "stride/tune/tune.hpp"

namespace {

const char* kUsage =
    "usage: stride-tune-fit [options] FILE.csv\n"
    "       stride-tune-fit --paper-model [--x-max A,B] [--u-max U]\n"
    "\n"
    "Fits a second-order model u -> d (fused-angle paper eq. 18) to a CSV with a header row (e.g.\n"
    "from stride-logexport), then prints its poles, Bryson weights, the LQR gain K and the PD\n"
    "gains of eq. (24).\n"
    "\n"
    "options:\n"
    "  --t COL          time column (default t; a name ending in 'utime' is read as microseconds)\n"
    "  --u COL          input column: corrective action activation (default u)\n"
    "  --d COL          output column: fused pitch deviation d_theta (default d)\n"
    "  --time-scale S   seconds per time unit (default: automatic)\n"
    "  --dt S           resampling period (default: median sample spacing)\n"
    "  --begin S        start of the analysis window, s after the first sample (default 0)\n"
    "  --end S          end of the analysis window, s after the first sample (default: all)\n"
    "  --phase COL      gait phase column: remove d's phase-locked part (the gait's own limit\n"
    "                   cycle) before the fit\n"
    "  --phase-bins N   bins of the gait cycle for --phase (default 36)\n"
    "  --skip S         transient skipped at the start of the window (default 0.5)\n"
    "  --iterations N   output-error (Steiglitz-McBride) iterations (default 30; 0 = ARX)\n"
    "  --x-max A,B      Bryson state maxima (default: max |x| of the model's simulated response)\n"
    "  --u-max U        Bryson input maximum (default: max |u - mean u| of the data)\n"
    "  --x-scale K      scale of the automatic state maxima (default 1)\n"
    "  --u-scale K      scale of the automatic input maximum (default 1)\n"
    "  --paper-model    tune the paper's identified model (eq. 19-20) instead of fitting a CSV\n"
    "  -h, --help       this text\n";

std::vector<double> parseList(const std::string& s, const std::string& opt) {
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double x = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0')
            throw std::invalid_argument(opt + ": '" + item + "' is not a number");
        v.push_back(x);
    }
    return v;
}

double parseNumber(const std::string& s, const std::string& opt) {
    const auto v = parseList(s, opt);
    if (v.size() != 1) throw std::invalid_argument(opt + " takes one number, got '" + s + "'");
    return v[0];
}

}  // namespace

int main(int argc, char** argv) {
    stride::tune::TuneOptions opt;
    std::string file;
    bool paper = false;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
                return argv[++i];
            };
            if (a == "-h" || a == "--help") {
                std::cout << kUsage;
                return 0;
            } else if (a == "--t")
                opt.time_column = value();
            else if (a == "--u")
                opt.input_column = value();
            else if (a == "--d")
                opt.output_column = value();
            else if (a == "--time-scale")
                opt.time_scale = parseNumber(value(), a);
            else if (a == "--dt")
                opt.dt_s = parseNumber(value(), a);
            else if (a == "--begin")
                opt.begin_s = parseNumber(value(), a);
            else if (a == "--end")
                opt.end_s = parseNumber(value(), a);
            else if (a == "--phase")
                opt.phase_column = value();
            else if (a == "--phase-bins")
                opt.phase_bins = static_cast<int>(parseNumber(value(), a));
            else if (a == "--skip")
                opt.skip_s = parseNumber(value(), a);
            else if (a == "--iterations")
                opt.output_error_iterations = static_cast<int>(parseNumber(value(), a));
            else if (a == "--x-max")
                opt.x_max = parseList(value(), a);
            else if (a == "--u-max")
                opt.u_max = parseNumber(value(), a);
            else if (a == "--x-scale")
                opt.x_max_scale = parseNumber(value(), a);
            else if (a == "--u-scale")
                opt.u_max_scale = parseNumber(value(), a);
            else if (a == "--paper-model")
                paper = true;
            else if (!a.empty() && a[0] == '-')
                throw std::invalid_argument("unknown option " + a);
            else if (file.empty())
                file = a;
            else
                throw std::invalid_argument("more than one input file given");
        }
        if (!paper && file.empty()) throw std::invalid_argument("no CSV file given");
        if (!opt.x_max.empty() && opt.x_max.size() != 2)
            throw std::invalid_argument("--x-max needs two values (one per state)");
    } catch (const std::exception& e) {
        std::cerr << "stride-tune-fit: " << e.what() << "\n\n" << kUsage;
        return 2;
    }
    try {
        if (paper) {
            // Default maxima for the paper model: 0.05 rad of d_theta, a matching second state,
            // activation 0.5 (the paper does not publish its values).
            const Eigen::Vector2d xm = opt.x_max.empty()
                                           ? Eigen::Vector2d(0.05, 0.05)
                                           : Eigen::Vector2d(opt.x_max[0], opt.x_max[1]);
            const double um = opt.u_max > 0.0 ? opt.u_max : 0.5;
            std::cout << "Paper model, eq. (19)-(20)\n";
            const auto m = stride::math::paperSagittalModel();
            std::cout << stride::tune::formatTuning(stride::tune::tuneModel(m, xm, um));
            return 0;
        }
        // Only the columns used: a log's string fields (controller, names) are skipped.
        std::vector<std::string> columns{opt.time_column, opt.input_column, opt.output_column};
        if (!opt.phase_column.empty()) columns.push_back(opt.phase_column);
        const auto table = stride::tune::readCsvFile(file, columns);
        const auto res = stride::tune::fitAndTune(table, opt);
        std::cout << "File: " << file << " (t = '" << opt.time_column << "', u = '"
                  << opt.input_column << "', d = '" << opt.output_column << "')\n"
                  << stride::tune::formatReport(res);
    } catch (const std::exception& e) {
        std::cerr << "stride-tune-fit: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
