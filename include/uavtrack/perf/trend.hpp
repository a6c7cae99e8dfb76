#pragma once
// reports/perf/latest.png.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "uavtrack/perf/history.hpp"

namespace uavtrack::perf {

struct TrendOptions {
  std::size_t last = 30;  // records shown (the newest)
  int panel_width = 420, panel_height = 230;
  int columns = 3;
};

/// The history as trend lines, one panel per benchmark and per instruction count, written as PNG.
void write_trend_png(const std::filesystem::path& path, const std::vector<Record>& history,
                     const TrendOptions& options = {});

}  // namespace uavtrack::perf
