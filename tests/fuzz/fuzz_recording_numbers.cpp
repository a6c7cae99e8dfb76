// recording.json's numbers, structure-aware: the input is a list of 4-byte edits of a valid
// recording (a few scans and a ground truth), each {which number, how, 2 bytes of argument}:
// huge, tiny, negative, zero, scaled, NaN-like text, integers past int64, a string, nesting
// around the number, or one of the recording's files swapped for a FIFO. The edited recording is
// opened with full verification; what opens must hold physical values only (finite, in the
// documented ranges, a rigid extrinsic), and a run evaluated through its extrinsic must give
// finite figures: a value that slips through aborts, a hang is libFuzzer's timeout.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/io/recording.hpp"

namespace {

using namespace uavtrack;
using Pointer = nlohmann::json::json_pointer;
namespace fs = std::filesystem;

const char* const kFiles[] = {"recording.json", "scans.utr", "groundtruth.tum"};

struct Base {
  fs::path dir = fuzz::scratch_dir() / "numbers";
  nlohmann::json meta;
  std::vector<Pointer> numbers;  // every number of `meta`, provenance included
  std::string files[3];          // the valid bytes of kFiles
};

void collect_numbers(const nlohmann::json& j, const Pointer& at, std::vector<Pointer>& out) {
  if (j.is_number()) out.push_back(at);
  if (j.is_object())
    for (const auto& [key, value] : j.items()) collect_numbers(value, at / key, out);
  if (j.is_array())
    for (std::size_t k = 0; k < j.size(); ++k) collect_numbers(j[k], at / k, out);
}

const Base& base() {
  static const Base b = [] {
    Base made;
    RecordingMeta meta;
    meta.sensor.parameters = {{"range_noise_m", 0.02}, {"footprint_samples", 8}};
    meta.sensor_to_world(0, 3) = 2.0;
    meta.initial_time_s = 1.0;
    meta.initial_position_world = {10.0, 0.5, 1.0};
    meta.provenance = {
        {"simulator", "fuzz"}, {"seed", 7}, {"scale", nlohmann::json::array({0.5, 2})}};
    fs::remove_all(made.dir);
    RecordingWriter writer(made.dir, meta);
    for (int k = 0; k < 4; ++k) {
      ScanBuffer scan;
      scan.start_ns = 1'000'000'000 + k * 10'000'000;
      for (int i = 0; i < 3; ++i)
        scan.push_back({8.0f + i, 0.5f, 1.0f, 10, 0, static_cast<std::uint8_t>(i), 1000u * i});
      writer.write_scan(scan.view());
    }
    Trajectory gt;
    for (int i = 0; i <= 4; ++i) gt.push_back(1.0 + 0.01 * i, {10.0 + 0.1 * i, 0.5, 1.0});
    writer.set_ground_truth(gt);
    writer.finish();
    made.meta = to_json(meta);
    collect_numbers(made.meta, Pointer(), made.numbers);
    for (int f = 0; f < 3; ++f) {
      std::ifstream in(made.dir / kFiles[f], std::ios::binary);
      made.files[f].assign(std::istreambuf_iterator<char>(in), {});
    }
    return made;
  }();
  return b;
}

// Text JSON cannot hold (NaN, Infinity, 1e999, ...) goes in as a placeholder string, replaced
// in the dumped text.
struct Edits {
  nlohmann::json meta;
  std::vector<std::string> raw;
  int fifo = -1;  // which of kFiles becomes a FIFO
};

void apply(Edits& e, const std::uint8_t* op) {
  const Base& b = base();
  const Pointer& at = b.numbers[op[0] % b.numbers.size()];
  const std::uint16_t arg = static_cast<std::uint16_t>(op[2] | (op[3] << 8));
  const auto raw = [&](const char* text) {
    e.meta[at] = "\x01raw" + std::to_string(e.raw.size()) + "\x01";
    e.raw.emplace_back(text);
  };
  const double value = e.meta[at].is_number() ? e.meta[at].get<double>() : 1.0;
  switch (op[1] % 16) {
    case 0: e.meta[at] = 1e308; break;
    case 1: e.meta[at] = -1e308; break;
    case 2: e.meta[at] = 5e-324; break;
    case 3: e.meta[at] = 1e-300 * (arg % 2 ? -1 : 1); break;
    case 4: e.meta[at] = -value; break;
    case 5: e.meta[at] = 0.0; break;
    case 6: e.meta[at] = value * std::pow(10.0, arg % 41 - 20.0); break;
    case 7: raw(arg % 2 ? "NaN" : "nan"); break;
    case 8: raw(arg % 2 ? "Infinity" : "-inf"); break;
    case 9: raw(arg % 2 ? "1e999" : "-1e999"); break;
    case 10: raw(arg % 2 ? "9223372036854775808" : "-9223372036854775809"); break;
    case 11: raw("18446744073709551616"); break;
    case 12: e.meta[at] = std::to_string(value); break;  // a number as a string
    case 13: {  // the number inside arg levels of arrays
      std::string text(arg, '[');
      text += "1" + std::string(arg, ']');
      raw(text.c_str());
      break;
    }
    case 14: {  // the bits of arg in the top of a double: subnormals, huge, NaN patterns
      const std::uint64_t bits = static_cast<std::uint64_t>(arg) << 48;
      double d;
      std::memcpy(&d, &bits, sizeof d);
      if (std::isfinite(d)) e.meta[at] = d; else raw("NaN");
      break;
    }
    default: e.fifo = arg % 3; break;
  }
}

std::string dump(const Edits& e) {
  std::string text = e.meta.dump();
  for (std::size_t k = 0; k < e.raw.size(); ++k) {
    const std::string placeholder = "\"\\u0001raw" + std::to_string(k) + "\\u0001\"";
    const std::size_t at = text.find(placeholder);
    if (at != std::string::npos) text.replace(at, placeholder.size(), e.raw[k]);
  }
  return text;
}

[[noreturn]] void slipped(const std::string& what) {
  std::fprintf(stderr, "recording_numbers: accepted %s\n", what.c_str());
  std::abort();
}

// What opened must be physical (docs/recording-format.md, "Ranges").
void check_accepted(const Recording& rec) {
  const RecordingMeta& m = rec.meta();
  if (rigid_transform_problem(m.sensor_to_world)) slipped("a non-rigid extrinsic");
  if (!(m.scan_period_s > 0 && m.scan_period_s <= 1)) slipped("a scan period out of range");
  if (!(m.sensor.point_rate_hz > 0 && m.sensor.point_rate_hz <= 1e8)) slipped("a point rate");
  if (!(m.initial_position_world.cwiseAbs().maxCoeff() <= kMaxWorldCoordinateM))
    slipped("an initial position out of range");
  // A run whose sensor-frame estimates sit on the target, taken through the extrinsic, as
  // `run` evaluates one (a NaN here once made the loss-event loop spin).
  FrameResults frames;
  const Eigen::Matrix4d world_to_sensor = m.sensor_to_world.inverse();
  for (std::size_t k = 0; k < rec.ground_truth().size(); ++k) {
    FrameResult f;
    f.stamp_s = rec.ground_truth().stamps[k];
    f.estimate = (world_to_sensor * rec.ground_truth().positions[k].homogeneous()).head<3>();
    f.detected = true;
    f.points = 3;
    frames.push_back(f);
  }
  RunEvaluation evaluation;
  try {
    evaluation = evaluate_run(frames, m, rec.ground_truth());
  } catch (const std::invalid_argument&) {
    return;  // nothing associated: the documented refusal
  }
  if (auto where = json_io::first_non_finite(to_json(evaluation)))
    slipped("a recording whose evaluation has a non-finite " + *where);
}

}  // namespace

UAVTRACK_FUZZ_TARGET(recording_numbers) {
  const Base& b = base();
  Edits edits{b.meta, {}, -1};
  for (std::size_t k = 0; k + 4 <= size && k < 64; k += 4) apply(edits, data + k);
  const std::string json = dump(edits);
  for (int f = 0; f < 3; ++f) {
    const fs::path path = b.dir / kFiles[f];
    fs::remove(path);
    if (f == edits.fifo) {
      ::mkfifo(path.c_str(), 0600);
    } else {
      fuzz::write_file(path, f == 0 ? std::string_view(json) : b.files[f]);
    }
  }
  return fuzz::guarded([&] { check_accepted(Recording::open(b.dir, Verify::all)); });
}
