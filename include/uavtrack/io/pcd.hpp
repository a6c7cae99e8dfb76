#pragma once
// PCD files (PCL's point cloud format, v0.7; ASCII and binary): reading for `import pcd`,
// writing for `export pcd`. Field names map as for PointCloud2: x y z, optional intensity /
// reflectivity, tag, line / ring, offset_time / t / time (integer ns, floating s).
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "uavtrack/io/scan.hpp"

namespace uavtrack {

struct PcdCloud {
  ScanBuffer scan;  // start_ns = the given stamp (its earliest point when times are negative)
  std::size_t dropped_non_finite = 0;
};

/// Parses a whole PCD file's bytes. InputError(source, "line N" / "byte N", ...).
PcdCloud parse_pcd(std::string_view bytes, const std::filesystem::path& source,
                   std::int64_t stamp_ns = 0);

enum class PcdEncoding { ascii, binary };

/// Fields x y z intensity (F4, the reflectivity) t (U4, ns from the scan's start) tag line (U1);
/// PCL and CloudCompare read them as they are, and parse_pcd reads them back bit for bit.
void write_pcd(std::ostream& out, const ScanView& scan, PcdEncoding encoding);

/// A stamp read from text, or why the text is not one.
struct ParsedStamp {
  std::optional<std::int64_t> ns;
  std::string problem;  // when !ns: e.g. "'9999999999' s is out of range (...)"
};

/// The stamp a file name carries: the trailing number of its stem, seconds when it has a
/// fraction or at most 15 digits ("1644735354.901.pcd", "12.pcd"; beyond 9223372036 s out of
/// range), nanoseconds with 19 digits ("1644735354901234567.pcd"). 16 to 18 digits are
/// rejected: microseconds (16) read as nanoseconds would squeeze a flight into a millisecond.
/// Exact: no floating point involved.
ParsedStamp stamp_from_name(std::string_view stem);

/// A decimal number of seconds ("1644735354.901234567") in nanoseconds, exactly; no sign, at
/// most nanosecond resolution, within int64 nanoseconds.
ParsedStamp parse_seconds_ns(std::string_view text);

}  // namespace uavtrack
