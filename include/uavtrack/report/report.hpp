#pragma once
// `uavtrack report DIR -o reports/NAME`: tables and figures of a sweep folder, written as
// report.md (PNG files beside it), a self-contained report.html (PNG inlined as base64),
// results.json and results.csv (one row per combination). Every file is written atomically and
// figures/ is replaced whole; other files in the folder are left alone.
#include <cstddef>
#include <filesystem>

namespace uavtrack::report {

struct ReportOptions {
  std::filesystem::path sweep_dir;
  std::filesystem::path out_dir;
  bool trajectories = true;  // one image per (recording, filter, N, mode) of the reference backend
};

struct ReportOutcome {
  std::size_t runs = 0;     // combinations found
  std::size_t missing = 0;  // planned but not (yet) run
  std::size_t figures = 0;  // PNG files written
};

/// Throws InputError when DIR is not a sweep folder (no sweep.json) or a file is corrupt.
ReportOutcome write_report(const ReportOptions& options);

}  // namespace uavtrack::report
