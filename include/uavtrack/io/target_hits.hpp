#pragma once
// Which returns of a scan came from the tracked target: only a simulator knows it, and it tells
// the evaluation "in the field of view" from "actually seen". Stored as the optional
// `target_hits.csv` of a recording (docs/recording-format.md); a recording without it has none.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace uavtrack {

/// One scan with at least one return on the target.
struct TargetHitScan {
  std::uint64_t scan = 0;             // index in scans.utr
  std::uint32_t points = 0;           // returns on the target, >= 1
  std::uint32_t first_offset_ns = 0;  // offset_ns of the first of them
  std::uint32_t last_offset_ns = 0;   // and of the last

  bool operator==(const TargetHitScan&) const = default;
};

/// The file's text: the header, then one row per entry.
std::string format_target_hits(std::span<const TargetHitScan> rows);

/// Parses the file (`source` names it in errors: "<source>: line N: <what>"), checking every row
/// against the recording: scan k has `scan_points[k]` points, offsets are <= max_offset_ns.
std::vector<TargetHitScan> parse_target_hits(std::string_view text,
                                             const std::filesystem::path& source,
                                             std::span<const std::uint32_t> scan_points,
                                             std::uint32_t max_offset_ns);

/// The writer's side of the same rules: std::invalid_argument naming the first bad entry.
void validate_target_hits(std::span<const TargetHitScan> rows,
                          std::span<const std::uint32_t> scan_points, std::uint32_t max_offset_ns);

}  // namespace uavtrack
