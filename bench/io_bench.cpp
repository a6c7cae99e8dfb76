// Recording I/O throughput: verified and lazy reads from page cache, streaming writes.
// Goal: a verified read (every checksum and point value) at >= 2 GB/s on one core.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kScans = 1000;
constexpr std::size_t kPointsPerScan = 2400;  // a Horizon scan at 100 Hz

std::vector<ScanBuffer> synthetic_scans() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> coordinate(-50.0f, 50.0f);
  std::vector<ScanBuffer> scans(kScans);
  for (std::size_t k = 0; k < kScans; ++k) {
    ScanBuffer& scan = scans[k];
    scan.start_ns = 1'690'000'000'000'000'000 + static_cast<std::int64_t>(k) * 10'000'000;
    scan.reserve(kPointsPerScan);
    for (std::size_t i = 0; i < kPointsPerScan; ++i)
      scan.push_back({coordinate(rng), coordinate(rng), coordinate(rng),
                      static_cast<std::uint8_t>(rng()), 0, static_cast<std::uint8_t>(i % 6),
                      static_cast<std::uint32_t>(i * 4166)});
  }
  return scans;
}

/// A scratch directory for the whole run, removed at exit.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("uavtrack_io_bench_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const Scratch& scratch() {
  static const Scratch s;
  return s;
}

void write_all(const fs::path& dir, const std::vector<ScanBuffer>& scans) {
  const RecordingMeta meta;
  RecordingWriter writer(dir, meta);
  for (const ScanBuffer& scan : scans) writer.write_scan(scan.view());
  writer.finish();
}

/// The recording every read benchmark uses, written once.
const fs::path& shared_recording() {
  static const fs::path dir = [] {
    const fs::path d = scratch().dir / "read.rec";
    write_all(d, synthetic_scans());
    return d;
  }();
  return dir;
}

void set_counters(benchmark::State& state, std::uint64_t points, std::uint64_t bytes) {
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(points) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_ReadVerified(benchmark::State& state) {
  const fs::path& dir = shared_recording();
  std::uint64_t points = 0;
  for (auto _ : state) {
    const Recording rec = Recording::open(dir, Verify::all);
    points = rec.point_count();
    benchmark::DoNotOptimize(points);
  }
  set_counters(state, points, fs::file_size(dir / "scans.utr"));
}
BENCHMARK(BM_ReadVerified)->Name("IO/ReadVerified")->Unit(benchmark::kMillisecond);

// Lazy open plus one pass over x, y, z: what a replay that trusts its input costs.
void BM_ReadLazy(benchmark::State& state) {
  const fs::path& dir = shared_recording();
  std::uint64_t points = 0;
  for (auto _ : state) {
    const Recording rec = Recording::open(dir, Verify::lazy);
    float sum = 0;
    for (const ScanView& scan : rec.scans())
      for (std::size_t i = 0; i < scan.size(); ++i) sum += scan.x[i] + scan.y[i] + scan.z[i];
    benchmark::DoNotOptimize(sum);
    points = rec.point_count();
  }
  set_counters(state, points, fs::file_size(dir / "scans.utr"));
}
BENCHMARK(BM_ReadLazy)->Name("IO/ReadLazy")->Unit(benchmark::kMillisecond);

void BM_RandomAccess(benchmark::State& state) {
  const Recording rec = Recording::open(shared_recording(), Verify::lazy);
  std::size_t k = 0;
  for (auto _ : state) {
    k = (k * 7919 + 13) % rec.scan_count();
    benchmark::DoNotOptimize(rec.scan(k).x.data());
  }
}
BENCHMARK(BM_RandomAccess)->Name("IO/RandomAccess");

void BM_Write(benchmark::State& state) {
  const std::vector<ScanBuffer> scans = synthetic_scans();
  const fs::path dir = scratch().dir / "write.rec";
  for (auto _ : state) write_all(dir, scans);
  set_counters(state, kScans * kPointsPerScan, fs::file_size(dir / "scans.utr"));
  fs::remove_all(dir);
}
BENCHMARK(BM_Write)->Name("IO/Write")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavtrack
