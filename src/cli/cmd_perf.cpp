// `uavtrack perf ...`: the pieces scripts/perf (`make perf`) is made of (docs/perf.md).
//   perf backends the search backends, one a line (what scripts/perf replays)
//   perf replay   a fixed tracker replay for callgrind (collection toggled on measured_replay)
//   perf simulate a short simulation for callgrind (toggled on measured_simulation)
//   perf record, perf compare: the history (cmd_perf_history.cpp)
#include <oneapi/tbb/global_control.h>

#include <iomanip>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/machine.hpp"
#include "uavtrack/eval/trackable_recording.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/perf/markdown.hpp"
#include "uavtrack/perf/trend.hpp"
#include "uavtrack/search/neighbor_search.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::cli {

/// Everything callgrind counts for a replay happens inside this function: scripts/perf runs
/// valgrind with --collect-atstart=no --toggle-collect='*measured_replay*'. Kept out of line
/// (and out of the anonymous namespace) so its name survives optimisation.
[[gnu::noinline]] FrameResults measured_replay(std::span<const ScanView> scans,
                                               const TrackStart& start,
                                               const TrackerConfig& config) {
  return track(scans, start, config);
}

/// The simulator's share: every scan of `simulator` cast on this thread, nothing written.
[[gnu::noinline]] std::uint64_t measured_simulation(const sim::Simulator& simulator,
                                                    ScanBuffer& scan) {
  std::uint64_t points = 0;
  for (std::size_t k = 0; k < simulator.scan_count(); ++k) {
    simulator.scan(k, scan);
    points += scan.size();
  }
  return points;
}

namespace {

struct ReplayOptions {
  std::string recording;
  std::string backend{kReferenceBackend};
  std::string filter = "kf";
  int scans_per_frame = 10;
  bool sliding = false;
  std::size_t max_scans = 0;  // 0: all
};

/// FNV-1a over the estimates: a replay prints it so two runs can be seen to agree.
std::uint64_t checksum(const FrameResults& frames) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) h = (h ^ bytes[k]) * 1099511628211ULL;
  };
  for (const FrameResult& f : frames) {
    mix(f.estimate.data(), sizeof(double) * 3);
    mix(&f.points, sizeof f.points);
  }
  return h;
}

int run_replay(const ReplayOptions& o) {
  // One thread: instruction counts must not depend on how TBB splits (or spins on) the work.
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  // The returns are taken before the measured replay, as in the sweep.
  const TrackableRecording recording(Recording::open(o.recording), o.max_scans);
  const std::span<const ScanView> scans = recording.scans();
  TrackerConfig config;
  config.filter = parse_filter(o.filter);
  config.backend = o.backend;
  config.integration.scans_per_frame = o.scans_per_frame;
  config.integration.sliding = o.sliding;
  make_search(config.backend);  // an unknown name fails here, before anything is measured

  const FrameResults frames = measured_replay(scans, recording.start(), config);
  std::size_t detected = 0;
  for (const FrameResult& f : frames) detected += f.detected ? 1 : 0;
  std::cout << "replay " << o.backend << " " << (o.sliding ? "sliding" : "tumbling")
            << " N=" << o.scans_per_frame << ": " << scans.size() << " scans, " << frames.size()
            << " frames, " << detected << " detected, checksum " << std::hex << std::setw(16)
            << std::setfill('0') << checksum(frames) << std::dec << "\n";
  return 0;
}

struct PerfSimulateOptions {
  std::string preset = "open-field-paper";
  double duration_s = 0.2;
  std::uint64_t seed = 1;
};

int run_perf_simulate(const PerfSimulateOptions& o) {
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  sim::PresetOverrides overrides;
  overrides.duration_s = o.duration_s;
  overrides.seed = o.seed;
  const sim::PreparedSimulation prepared =
      sim::prepare_simulation(sim::find_preset(o.preset), overrides);
  ScanBuffer scan;
  const std::uint64_t points = measured_simulation(prepared.simulator, scan);
  std::cout << "simulate " << o.preset << ": " << prepared.simulator.scan_count() << " scans, "
            << points << " points\n";
  return 0;
}

CommandRegistration register_perf{
    "perf", [](CLI::App& app) {
      CLI::App* perf =
          group(app, "perf", "Per-commit performance tracking (scripts/perf, make perf)");

      auto* backends = perf->add_subcommand("backends", "The search backends built in, one a line");
      on_run(backends, [] {
        for (const std::string& name : search_backend_names()) std::cout << name << "\n";
        return 0;
      });

      auto* replay = perf->add_subcommand("replay", "A fixed tracker replay, for callgrind");
      auto r = std::make_shared<ReplayOptions>();
      replay->add_option("--rec", r->recording, "Recording directory")->required();
      replay->add_option("--backend", r->backend, "Search backend")->capture_default_str();
      replay->add_option("--filter", r->filter, "kf | ekf | cv | cv-ekf | imm")
          ->capture_default_str();
      replay->add_option("--scans", r->scans_per_frame, "N: scans per frame")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      replay->add_flag("--sliding", r->sliding, "Sliding window (default tumbling)");
      replay->add_option("--max-scans", r->max_scans, "Only the first scans (0: all)")
          ->capture_default_str();
      on_run(replay, [r] { return run_replay(*r); });

      auto* simulate =
          perf->add_subcommand("simulate", "A short in-memory simulation, for callgrind");
      auto s = std::make_shared<PerfSimulateOptions>();
      simulate->add_option("--preset", s->preset, "Preset name or file")->capture_default_str();
      simulate->add_option("--duration", s->duration_s, "Seconds to simulate")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      simulate->add_option("--seed", s->seed, "Random seed")->capture_default_str();
      on_run(simulate, [s] { return run_perf_simulate(*s); });
    }};

}  // namespace
}  // namespace uavtrack::cli
