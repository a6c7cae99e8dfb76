#pragma once
// `uavtrack report DIR... -o reports/NAME`: tables and figures of sweep folders (several are
// reported as one dataset: report/sweep_data.hpp's load_sweeps), written as
// report.md (PNG files beside it), a self-contained report.html (PNG inlined as base64),
// results.json and results.csv (one row per combination). Every file is written atomically and
// figures/ is replaced whole; other files in the folder are left alone.
#include <cstddef>
#include <filesystem>
#include <vector>

namespace uavtrack::report {

struct ReportOptions {
  std::vector<std::filesystem::path> sweep_dirs;
  std::filesystem::path out_dir;
  // One image per (recording, filter, N, mode) of the reference backend, for the recordings of
  // the first folder (a dataset of many flights would give thousands).
  bool trajectories = true;
};

struct ReportOutcome {
  std::size_t runs = 0;     // combinations found
  std::size_t all_targets_runs = 0;  // runs of all-targets sweeps found
  std::size_t missing = 0;  // planned but not (yet) run
  std::size_t figures = 0;  // PNG files written
};

/// Throws InputError when a DIR is not a sweep folder (no sweep.json) or a file is corrupt.
ReportOutcome write_report(const ReportOptions& options);

}  // namespace uavtrack::report
