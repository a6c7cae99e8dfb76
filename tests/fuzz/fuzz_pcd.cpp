// PCD files (parse_pcd), ASCII and binary.
#include "fuzz_support.hpp"
#include "uavtrack/io/pcd.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavtrack;
  return fuzz::guarded(
      [&] { (void)parse_pcd(fuzz::as_text(data, size), "fuzz.pcd", 1'000'000'000); });
}
