// Livox LVX v1.1 (parse_lvx).
#include "fuzz_support.hpp"
#include "uavtrack/io/lvx.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace uavtrack;
  return fuzz::guarded([&] {
    std::size_t points = 0;
    parse_lvx({data, size}, "fuzz.lvx",
              [&](ScanBuffer&& frame, std::size_t, const std::string&) { points += frame.size(); });
  });
}
