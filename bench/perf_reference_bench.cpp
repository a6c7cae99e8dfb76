// Perf/ReferenceKernel: the yardstick `uavtrack perf compare` divides every time by. A fixed
// amount of scalar work whose speed follows the machine's (clock, turbo, a noisy neighbour on
// the host) but never the project's code, so a run on a slower machine is not a regression.
// A serial xorshift chain (integer latency), a dependent double sum (FP latency) and lookups in a
// 64 KiB table (L1/L2 latency): the resources the search and tracking benchmarks spend.
//
// NEVER CHANGE THIS KERNEL: its history is what makes old and new times comparable. A different
// kernel needs a different name (and starts a new normalisation).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

namespace uavtrack {
namespace {

constexpr int kSteps = 1 << 20;
constexpr std::size_t kTable = 1 << 14;  // floats: 64 KiB

const std::array<float, kTable>& table() {
  static const std::array<float, kTable> values = [] {
    std::array<float, kTable> v{};
    std::uint32_t s = 12345;
    for (float& x : v) x = static_cast<float>((s = s * 1664525u + 1013904223u) >> 8) * 0x1p-24f;
    return v;
  }();
  return values;
}

void reference_kernel(benchmark::State& state) {
  const std::array<float, kTable>& lookup = table();
  for (auto _ : state) {
    std::uint64_t x = 0x9E3779B97F4A7C15ULL;
    double sum = 0;
    for (int i = 0; i < kSteps; ++i) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      sum += lookup[x & (kTable - 1)] + static_cast<double>(x >> 40) * 0x1p-24;
    }
    benchmark::DoNotOptimize(sum);
  }
}

const int kRegistered = [] {
  benchmark::RegisterBenchmark("Perf/ReferenceKernel", reference_kernel)
      ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace
}  // namespace uavtrack
