// The recording reader: the input is split into recording.json, groundtruth.tum and scans.utr
// (two little-endian u16 lengths first), written to a private directory and opened with full
// verification; every scan is then read.
#include <cstring>

#include "fuzz_support.hpp"
#include "uavtrack/io/recording.hpp"

UAVTRACK_FUZZ_TARGET(recording) {
  using namespace uavtrack;
  if (size < 4) return 0;
  std::uint16_t json_len, tum_len;
  std::memcpy(&json_len, data, 2);
  std::memcpy(&tum_len, data + 2, 2);
  std::string_view rest = fuzz::as_text(data + 4, size - 4);
  const std::string_view json = rest.substr(0, json_len);
  rest.remove_prefix(json.size());
  const std::string_view tum = rest.substr(0, tum_len);
  rest.remove_prefix(tum.size());
  const auto dir = fuzz::scratch_dir() / "rec";
  std::filesystem::create_directories(dir);
  fuzz::write_file(dir / "recording.json", json);
  if (tum_len > 0)
    fuzz::write_file(dir / "groundtruth.tum", tum);
  else
    std::filesystem::remove(dir / "groundtruth.tum");
  fuzz::write_file(dir / "scans.utr", rest);
  return fuzz::guarded([&] {
    const Recording rec = Recording::open(dir, Verify::all);
    double sum = 0;
    for (const ScanView& scan : rec.scans())
      for (std::size_t i = 0; i < scan.size(); ++i) sum += scan.x[i] + scan.offset_ns[i];
    volatile double sink = sum;
    (void)sink;
  });
}
