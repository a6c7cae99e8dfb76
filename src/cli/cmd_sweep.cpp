// `uavtrack sweep`: every filter x N x mode x backend x radius combination over recordings (or,
// with --all-targets, the multi-target tracker per profile x N x mode),
// resumable, shardable; see docs/sweep.md.
#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/runner.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/track/filter_registry.hpp"
#include "uavtrack/track/profile.hpp"

namespace uavtrack::cli {
namespace {

// The engine's options are bound directly (their defaults are engine::SweepOptions'); the
// others are text parsed in run().
struct SweepCliOptions {
  engine::SweepOptions engine;
  std::string config, output, shard = "1/1", progress = "auto",
                              verify_frames = std::to_string(engine.verify_frames);
  std::vector<std::string> recordings, filters, trackers, modes, backends, scans_per_frame;
  std::vector<double> radii;
  bool sliding = false, quiet = false, no_timing = false, all_targets = false;
  std::size_t stop_self_after = 0;  // a test's seam: see --stop-self-after
};

// "a,b,c": how an axis' default is shown.
template <class Values, class Text>
std::string listed(const Values& values, Text text) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ",") + text(v);
  return out;
}

std::atomic<bool> g_stop{false};

// First SIGINT/SIGTERM: start nothing new; running tasks (one group each, which can take minutes
// for a rebuild-per-frame backend over a long recording) get a grace period, then are abandoned:
// the watchdog takes the store's write lock, so no result file is half-written, and exits 130.
// Every finished combination is already on disk. A second signal kills at once (default action).
extern "C" void request_stop(int signal) {
  g_stop.store(true);
  std::signal(signal, SIG_DFL);
}

engine::SweepSpec build_spec(const SweepCliOptions& o, const CLI::App& sub) {
  engine::SweepSpec spec;
  if (!o.config.empty())
    spec = engine::spec_from_json(json_io::read_file(o.config), o.config, spec);
  if (!o.recordings.empty()) spec.recordings.assign(o.recordings.begin(), o.recordings.end());
  if (sub.count("--trackers")) spec.trackers = engine::load_profiles(o.trackers);
  if (sub.count("--filters")) {
    spec.filters.clear();
    for (const auto& f : o.filters) spec.filters.push_back(parse_filter(f));
  }
  if (sub.count("--scans")) {
    spec.scans_per_frame.clear();
    for (const auto& n : o.scans_per_frame)
      spec.scans_per_frame.push_back(
          naming_flags({{"scans", "--scans"}}, [&] { return ScanCount::parse(n); }));
  }
  if (sub.count("--backends")) spec.backends = engine::expand_backends(o.backends);
  if (sub.count("--radii")) spec.radii = o.radii;
  if (sub.count("--modes")) {
    spec.sliding.clear();
    for (const auto& m : o.modes) spec.sliding.push_back(m == "sliding");
  }
  if (o.sliding && std::find(spec.sliding.begin(), spec.sliding.end(), true) == spec.sliding.end())
    spec.sliding.push_back(true);
  if (o.all_targets) spec.all_targets = true;
  engine::default_all_targets_trackers(spec);
  return spec;
}

// The spec's fields are the config file's keys and, with "--", the flags: an error names the flag
// when it was given, else the config file's key.
void validate(const engine::SweepSpec& spec, const SweepCliOptions& o, const CLI::App& sub) {
  try {
    engine::validate(spec);
  } catch (const SettingError& e) {
    const std::string flag = "--" + e.field();
    if (!o.config.empty() && sub.count(flag) == 0)
      throw InputError(o.config, e.field(), e.problem());
    throw UsageError(flag + ": " + e.problem());
  }
}

std::size_t verify_frames(const std::string& text) {
  if (text == "all") return engine::kVerifyAllFrames;
  std::size_t frames = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), frames);
  if (ec != std::errc{} || end != text.data() + text.size() || frames == 0)
    throw UsageError("sweep: --verify-frames: expected a frame count >= 1 or 'all', got '" + text +
                     "'");
  return frames;
}

engine::ProgressMode progress_mode(const SweepCliOptions& o) {
  if (o.quiet) return engine::ProgressMode::quiet;
  if (o.progress == "bar") return engine::ProgressMode::bar;
  if (o.progress == "lines") return engine::ProgressMode::lines;
  return engine::ProgressMode::automatic;
}

int run(const SweepCliOptions& o, const CLI::App& sub) {
  const engine::SweepSpec spec = build_spec(o, sub);
  validate(spec, o, sub);
  engine::SweepOptions options = o.engine;
  options.out_dir = o.output;
  options.shard =
      naming_flags({{"shard", "--shard"}}, [&] { return engine::parse_shard(o.shard); });
  options.progress = progress_mode(o);
  options.stop = &g_stop;
  options.timing = !o.no_timing;
  options.verify_frames = verify_frames(o.verify_frames);
  if (o.stop_self_after > 0)
    options.on_run_stored =
        [after = o.stop_self_after,
         stored = std::make_shared<std::atomic<std::size_t>>(0)](const engine::Combination&) {
          if (++*stored == after) std::raise(SIGSTOP);
        };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::atomic<bool> finished{false};
  std::thread watchdog([&] {
    while (!finished && !g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (int i = 0; i < 40 && !finished; ++i)  // 2 s of grace
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (finished) return;
    std::lock_guard lock(engine::ResultStore::write_mutex());
    std::cerr << "\nuavtrack: sweep interrupted; running tasks abandoned, finished results kept; "
                 "run the same command again to resume\n";
    std::_Exit(130);
  });
  engine::SweepOutcome outcome;
  try {
    outcome = engine::run_sweep(spec, options);
  } catch (...) {
    finished = true;
    watchdog.join();
    throw;
  }
  finished = true;
  watchdog.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!o.quiet)
    std::cerr << o.output << ": " << outcome.skipped + outcome.reused.size() + outcome.ran << "/"
              << outcome.in_shard << " combinations (" << outcome.ran << " run now, "
              << outcome.skipped << " already done by this code, " << outcome.reused.size()
              << " reused from other code) in "
              << engine::Progress::format_duration(outcome.accuracy_s) << ", timing pass "
              << engine::Progress::format_duration(outcome.timing_s) << "\n";
  if (outcome.interrupted) {
    std::cerr << "uavtrack: sweep interrupted; finished results are kept, run the same command "
                 "again to resume\n";
    return 130;
  }
  return 0;
}

CommandRegistration register_sweep{
    "sweep", [](CLI::App& app) {
      auto* sub = app.add_subcommand("sweep", "Run every filter x N x mode x backend combination");
      auto o = std::make_shared<SweepCliOptions>();
      const engine::SweepSpec defaults;
      sub->add_option("REC", o->recordings, "Recording directories");
      sub->add_option("--config", o->config, "JSON sweep config (axes and tracker parameters)")
          ->check(CLI::ExistingFile);
      sub->add_option("--filters", o->filters, "Filters: " + filter_names_help(","))
          ->delimiter(',');
      sub->add_option("--trackers", o->trackers,
                      "Tracker profiles swept side by side (datasets/trackers: " +
                          tracker_profile_names(sim::default_datasets_dir()) +
                          "); "
                          "robust runs on the exact backends only")
          ->delimiter(',');
      sub->add_option("--scans", o->scans_per_frame,
                      "Integration rates N, e.g. 2,5,10,20,50; 'adaptive': N chosen per frame")
          ->delimiter(',')
          ->default_str(listed(defaults.scans_per_frame, [](ScanCount n) { return n.label(); }));
      sub->add_option("--modes", o->modes, "Integration modes: tumbling,sliding")
          ->delimiter(',')
          ->default_str(
              listed(defaults.sliding,
                     [](bool sliding) { return std::string(engine::mode_name(sliding)); }))
          ->check(CLI::IsMember({"tumbling", "sliding"}));
      sub->add_flag("--sliding", o->sliding, "Also run the sliding mode (tumbling and sliding)");
      sub->add_flag("--all-targets", o->all_targets,
                    "Sweep the multi-target tracker (run --all-targets) instead: per recording "
                    "(two targets or more), profile (default robust), N and mode, its "
                    "multi-target metrics");
      sub->add_option("--backends", o->backends, "Search backends, or 'all'")
          ->delimiter(',')
          ->default_str(listed(defaults.backends, [](const std::string& b) { return b; }));
      sub->add_option("--radii", o->radii, "Search radii in metres")->delimiter(',');
      sub->add_option("--threads", o->engine.threads, "Worker threads (0: every core)")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub->add_option("--shard", o->shard, "Run the K-th of N deterministic parts (K/N)")
          ->capture_default_str();
      sub->add_option("--progress", o->progress, "auto, bar or lines")
          ->check(CLI::IsMember({"auto", "bar", "lines"}));
      sub->add_flag("-q,--quiet", o->quiet, "No progress output");
      sub->add_flag("--no-timing", o->no_timing, "Skip the latency timing pass");
      sub->add_option("--verify-frames", o->verify_frames,
                      "Frames of an exact backend checked against brute force before it is "
                      "given brute force's results, and of an approximate backend against its "
                      "fast path's (N or 'all')")
          ->capture_default_str();
      sub->add_flag("--reuse-results-from-other-code", o->engine.reuse_other_code,
                    "Take finished results of another build for this one's (listed on stderr)");
      sub->add_option("--timing-frames", o->engine.timing_max_frames,
                      "Frames timed per group at most")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub->add_option("--timing-budget", o->engine.timing_budget_s,
                      "Seconds of timing per group (about)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub->add_option("-o,--output", o->output, "Result folder (resumed when it exists)")
          ->required();
      // Hidden, for tests: the process stops itself (SIGSTOP) once the N-th run file is on
      // disk, so that a test signals it at a known point (tests/cli/test_cli_sweep_signals.cpp).
      sub->add_option("--stop-self-after", o->stop_self_after)->group("");
      on_run(sub, [o, sub] { return run(*o, *sub); });
    }};

}  // namespace
}  // namespace uavtrack::cli
