// The TIERS motion-capture CSV (read_mocap_csv reads a file: the input is written to one).
#include "fuzz_support.hpp"
#include "uavtrack/io/mocap.hpp"

UAVTRACK_FUZZ_TARGET(mocap) {
  using namespace uavtrack;
  const auto path = fuzz::scratch_dir() / "mocap.csv";
  fuzz::write_file(path, fuzz::as_text(data, size));
  return fuzz::guarded([&] {
    MocapReport report;
    (void)read_mocap_csv(path, {}, &report);
  });
}
