// target_hits.csv (docs/recording-format.md): one row per scan with returns on the target.
#include "uavtrack/io/target_hits.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

#include "text_file.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

constexpr std::string_view kHeader = "scan,points,first_offset_ns,last_offset_ns";

/// The rules every row obeys; "" when `row` (after `previous`, if any) keeps them.
std::string problem(const TargetHitScan& row, const TargetHitScan* previous,
                    std::span<const std::uint32_t> scan_points, std::uint32_t max_offset_ns) {
  const std::string scan = "scan " + std::to_string(row.scan);
  if (previous && row.scan <= previous->scan)
    return scan + " is not after the previous row's " + std::to_string(previous->scan);
  if (row.scan >= scan_points.size())
    return scan + " is beyond the recording's " + std::to_string(scan_points.size()) + " scans";
  if (row.points == 0)
    return scan + ": points must be at least 1 (scans without hits are not listed)";
  if (row.points > scan_points[row.scan])
    return scan + ": points " + std::to_string(row.points) + " exceed the scan's " +
           std::to_string(scan_points[row.scan]) + " points";
  if (row.first_offset_ns > row.last_offset_ns)
    return scan + ": first_offset_ns " + std::to_string(row.first_offset_ns) +
           " is after last_offset_ns " + std::to_string(row.last_offset_ns);
  if (row.last_offset_ns > max_offset_ns)
    return scan + ": last_offset_ns " + std::to_string(row.last_offset_ns) +
           " is beyond four scan periods (" + std::to_string(max_offset_ns) + " ns)";
  if (row.points == 1 && row.first_offset_ns != row.last_offset_ns)
    return scan + ": one point, but first_offset_ns and last_offset_ns differ";
  return {};
}

template <class T>
bool parse_unsigned(std::string_view field, T& out) {
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, out);
  return !field.empty() && ec == std::errc() && ptr == end;
}

TargetHitScan parse_row(std::string_view line, const std::filesystem::path& source,
                        std::size_t line_no) {
  std::array<std::string_view, 4> fields;
  std::size_t n = 0;
  for (std::size_t begin = 0;; ++n) {
    const std::size_t comma = line.find(',', begin);
    if (n < fields.size()) fields[n] = line.substr(begin, comma - begin);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  if (++n != fields.size())
    throw InputError(source, at_line(line_no),
                     "expected 4 comma-separated fields (" + std::string(kHeader) + "), found " +
                         std::to_string(n));
  TargetHitScan row;
  static constexpr const char* kNames[] = {"scan", "points", "first_offset_ns", "last_offset_ns"};
  const bool ok[] = {parse_unsigned(fields[0], row.scan), parse_unsigned(fields[1], row.points),
                     parse_unsigned(fields[2], row.first_offset_ns),
                     parse_unsigned(fields[3], row.last_offset_ns)};
  for (std::size_t c = 0; c < fields.size(); ++c)
    if (!ok[c])
      throw InputError(source, at_line(line_no),
                       std::string(kNames[c]) + " '" + std::string(fields[c]) +
                           "' is not an unsigned integer in range");
  return row;
}

}  // namespace

std::string format_target_hits(std::span<const TargetHitScan> rows) {
  std::string out(kHeader);
  out += '\n';
  for (const TargetHitScan& r : rows)
    out += std::to_string(r.scan) + ',' + std::to_string(r.points) + ',' +
           std::to_string(r.first_offset_ns) + ',' + std::to_string(r.last_offset_ns) + '\n';
  return out;
}

std::vector<TargetHitScan> parse_target_hits(std::string_view text,
                                             const std::filesystem::path& source,
                                             std::span<const std::uint32_t> scan_points,
                                             std::uint32_t max_offset_ns) {
  std::vector<TargetHitScan> rows;
  bool header = false;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (line_no == 1) {
      if (line != kHeader)
        throw InputError(source, at_line(1), "expected the header '" + std::string(kHeader) + "'");
      header = true;
      return;
    }
    const TargetHitScan row = parse_row(line, source, line_no);
    if (auto why = problem(row, rows.empty() ? nullptr : &rows.back(), scan_points, max_offset_ns);
        !why.empty())
      throw InputError(source, at_line(line_no), why);
    rows.push_back(row);
  });
  if (!header)
    throw InputError(source, at_line(1),
                     "empty file (expected the header '" + std::string(kHeader) + "')");
  return rows;
}

void validate_target_hits(std::span<const TargetHitScan> rows,
                          std::span<const std::uint32_t> scan_points, std::uint32_t max_offset_ns) {
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (auto why = problem(rows[k], k > 0 ? &rows[k - 1] : nullptr, scan_points, max_offset_ns);
        !why.empty())
      throw std::invalid_argument("RecordingWriter: target hits: " + why);
}

}  // namespace uavtrack
