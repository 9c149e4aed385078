// CSV files and gnuplot PNGs for the LIPM bench (the tool's only I/O).
#pragma once

#include <string>
#include <vector>

#include "stride/lipm_bench/scenarios.hpp"

namespace stride::lipm_bench {

/// Time series: t, CoM, CoM velocity, DCM, stance foot, swing foot, landing target, T, push.
bool writeSamplesCsv(const SimResult& r, const std::string& path);
/// One row per completed step (footprints, durations, offsets, bound flags).
bool writeStepsCsv(const SimResult& r, const std::string& path);
bool writeS7Csv(const std::vector<S7Row>& rows, const std::string& path);

bool gnuplotAvailable();
/// Fig. 2/3-like plots from the S6 CSVs in `dir` (prefixes s6_fixed / s6_adaptive); Fig. 4-like
/// from s7_max_push.csv. Return false (with a message on stderr) if gnuplot fails.
bool plotS6(const std::string& dir);
bool plotS7(const std::string& dir);

}  // namespace stride::lipm_bench
