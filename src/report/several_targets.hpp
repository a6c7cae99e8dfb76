#pragma once
// The report's "Several targets" section: the runs of all-targets sweeps (every target tracked
// at once, engine SweepSpec::all_targets), one table row per recording x profile x N x mode with
// its multi-target figures, a figure of IDF1 against N, and their rows in results.json and
// results-all-targets.csv. Nothing of it when no sweep carried such runs.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "document.hpp"
#include "sweep_data.hpp"

namespace uavtrack::report {

/// The table's header and rows (numbers rounded to 3 decimals: 0.953).
std::vector<std::string> several_targets_header();
std::vector<std::vector<std::string>> several_targets_rows(const SweepData& data);

/// IDF1 against N, a line per recording (and profile), a panel per mode; nullopt without runs.
std::optional<Png> idf1_figure(const SweepData& data);

/// results.json's "all_targets_runs" (full precision).
nlohmann::json several_targets_json(const SweepData& data);
/// dir/results-all-targets.csv, or none (an earlier report's removed) without such runs.
void several_targets_csv(const SweepData& data, const std::filesystem::path& dir);

/// The section's heading, what its figures are and the table (the figure: idf1_figure).
void several_targets_text(Document& doc, const SweepData& data);

}  // namespace uavtrack::report
