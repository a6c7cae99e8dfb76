// The simulator's speed: beams of the scan pattern, and rays cast into the open field (the
// goal: 60 s of Horizon, 14.4 M rays, in 6 s or less on 2 cores, i.e. >= 2.4 M rays/s).
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <vector>

#include "uavtrack/sim/preset.hpp"
#include "uavtrack/sim/scan_pattern.hpp"

namespace {

using namespace uavtrack;

void BM_SimPatternBeams(benchmark::State& state) {
  const sim::HorizonScanPattern pattern;
  std::uint64_t i = 0;
  double sink = 0.0;
  for (auto _ : state) {
    for (int k = 0; k < 2400; ++k) sink += pattern.beam(i++).azimuth_deg;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * 2400);
}
BENCHMARK(BM_SimPatternBeams)->Name("Sim/PatternBeams");

const sim::Simulator& open_field() {
  static const sim::PreparedSimulation prepared =
      sim::prepare_simulation(sim::find_preset("open-field-paper"));
  return prepared.simulator;
}

// Rays per second over scans spread through the whole flight (near and far target).
void cast_scans(benchmark::State& state, int threads) {
  const sim::Simulator& sim = open_field();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  constexpr std::size_t kScans = 100;
  std::vector<ScanBuffer> scans(kScans);
  std::size_t round = 0;
  for (auto _ : state) {
    const std::size_t stride = sim.scan_count() / kScans;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kScans), [&](const auto& r) {
      for (std::size_t j = r.begin(); j < r.end(); ++j)
        sim.scan((j * stride + round) % sim.scan_count(), scans[j]);
    });
    ++round;
    benchmark::DoNotOptimize(scans.front().x.data());
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(kScans * sim.points_per_scan()));
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kScans * sim.points_per_scan()),
                         benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kScans) * sim.config().scan_period_s,
      benchmark::Counter::kIsRate);
}
void BM_SimCastOpenField1(benchmark::State& state) {
  cast_scans(state, 1);
}
void BM_SimCastOpenField2(benchmark::State& state) {
  cast_scans(state, 2);
}
BENCHMARK(BM_SimCastOpenField1)
    ->Name("Sim/CastOpenField/threads:1")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimCastOpenField2)
    ->Name("Sim/CastOpenField/threads:2")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
