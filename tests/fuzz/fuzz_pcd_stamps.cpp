// PCD stamps: a file name's trailing number (stamp_from_name) and the lines of a --stamps file
// (parse_seconds_ns). Split at the first NUL: the name, then the file. A stamp must be a
// non-negative number of nanoseconds, or come with its problem.
#include <cstdlib>

#include "fuzz_support.hpp"
#include "uavtrack/io/pcd.hpp"

namespace {
void check_stamp(const uavtrack::ParsedStamp& stamp) {
  if (stamp.ns ? *stamp.ns < 0 || !stamp.problem.empty() : stamp.problem.empty()) std::abort();
}
}  // namespace

UAVTRACK_FUZZ_TARGET(pcd_stamps) {
  using namespace uavtrack;
  auto [name, lines] = fuzz::split_at_nul(fuzz::as_text(data, size));
  check_stamp(stamp_from_name(name));
  while (!lines.empty()) {
    const std::size_t end = lines.find('\n');
    check_stamp(parse_seconds_ns(lines.substr(0, end)));
    lines.remove_prefix(end == std::string_view::npos ? lines.size() : end + 1);
  }
  return 0;
}
