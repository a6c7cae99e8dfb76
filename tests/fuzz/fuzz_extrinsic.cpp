// `import --extrinsic FILE` (read_extrinsic): JSON or 16 numbers, a rigid transform or an
// InputError.
#include "fuzz_support.hpp"
#include "uavtrack/io/importers.hpp"

UAVTRACK_FUZZ_TARGET(extrinsic) {
  using namespace uavtrack;
  const auto path = fuzz::scratch_dir() / "extrinsic.json";
  fuzz::write_file(path, fuzz::as_text(data, size));
  return fuzz::guarded([&] { (void)read_extrinsic(path); });
}
