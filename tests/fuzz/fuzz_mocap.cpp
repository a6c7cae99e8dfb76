// The TIERS motion-capture CSV (read_mocap_csv reads a file: the input is written to one).
#include "fuzz_support.hpp"
#include "uavtrack/io/mocap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavtrack;
  const auto path = fuzz::scratch_dir() / "mocap.csv";
  fuzz::write_file(path, fuzz::as_text(data, size));
  return fuzz::guarded([&] {
    MocapReport report;
    (void)read_mocap_csv(path, {}, &report);
  });
}
