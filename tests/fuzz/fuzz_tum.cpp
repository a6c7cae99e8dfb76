// TUM trajectory text (parse_tum).
#include "fuzz_support.hpp"
#include "uavtrack/io/trajectory.hpp"

UAVTRACK_FUZZ_TARGET(tum) {
  return uavtrack::fuzz::guarded([&] {
    const uavtrack::Trajectory t =
        uavtrack::parse_tum(uavtrack::fuzz::as_text(data, size), "fuzz.tum");
    (void)uavtrack::format_tum(t);  // whatever parses must format
  });
}
