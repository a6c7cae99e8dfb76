// Livox LVX v1.1 (parse_lvx) into the real import back end; an odd size re-cuts into 10 ms scans.
#include <functional>

#include "fuzz_support.hpp"
#include "uavtrack/io/lvx.hpp"

UAVTRACK_FUZZ_TARGET(lvx) {
  using namespace uavtrack;
  return fuzz::guarded([&] {
    fuzz::ImportSink sink(fuzz::as_text(data, size), size % 2 == 1);
    parse_lvx({data, size}, "fuzz.lvx", std::ref(sink));
    sink.finish();
  });
}
