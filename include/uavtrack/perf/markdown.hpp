#pragma once
// reports/perf/latest.md.
#include <string>
#include <vector>

#include "uavtrack/perf/compare.hpp"

namespace uavtrack::perf {

/// The newest record and its comparisons as Markdown tables.
std::string format_markdown(const std::vector<Record>& history,
                            const std::vector<Comparison>& comparisons,
                            const Thresholds& thresholds);

}  // namespace uavtrack::perf
