#pragma once
// results.csv and results.json: a row per finished run, its columns named by the result field
// lists (eval/result_fields.hpp), and the paper's Table 1 they are compared with.
#include <filesystem>
#include <map>
#include <string>

#include "sweep_data.hpp"

namespace uavtrack::report {

// The paper's Table 1 (mean APE in metres); its CV (tracking by detection) has no N.
inline const std::map<std::string, std::map<int, double>> kPaperMean{
    {"kf", {{2, 0.0567}, {5, 0.7947}, {10, 1.270}, {20, 0.6874}, {50, 0.7031}}},
    {"ekf", {{2, 1.5035}, {5, 3.3204}, {10, 3.4882}, {20, 3.5478}, {50, 3.6881}}}};
inline constexpr double kPaperCv = 0.0791;

/// `v` with `decimals` decimals; "—" when not finite.
std::string fixed(double v, int decimals);

/// Writes dir/results.csv and dir/results.json atomically.
void results_files(const SweepData& data, const std::filesystem::path& dir);

}  // namespace uavtrack::report
