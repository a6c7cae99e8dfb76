// PCD files (parse_pcd), ASCII and binary, into the real import back end.
#include "fuzz_support.hpp"
#include "uavtrack/io/pcd.hpp"

UAVTRACK_FUZZ_TARGET(pcd) {
  using namespace uavtrack;
  return fuzz::guarded([&] {
    PcdCloud cloud = parse_pcd(fuzz::as_text(data, size), "fuzz.pcd", 1'000'000'000);
    fuzz::ImportSink sink(fuzz::as_text(data, size), false);
    sink(std::move(cloud.scan), cloud.dropped_non_finite, "fuzz.pcd");
    sink.finish();
  });
}
