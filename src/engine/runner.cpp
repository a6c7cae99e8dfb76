#include "uavtrack/engine/runner.hpp"

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

#include "sweep_phases.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/code_id.hpp"
#include "uavtrack/engine/machine.hpp"
#include "uavtrack/engine/reuse.hpp"
#include "uavtrack/engine/run_record.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/eval/trackable_recording.hpp"
#include "uavtrack/track/integration.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::engine {
namespace sweep {
namespace {

// 1. Every recording opened: lazily to plan (index and metadata only), or verified and ready
// to track (every checksum checked, the returns made: Loaded::tracked).
std::vector<Loaded> open_recordings(const SweepSpec& spec, Verify verify) {
  std::vector<Loaded> recordings;
  for (const auto& path : spec.recordings) {
    Recording recording = Recording::open(path, verify);
    if (recording.ground_truth().empty())
      throw InputError(path, "groundtruth.tum", "a sweep needs the recording's ground truth");
    Loaded loaded{describe(recording), {}, {}};
    if (verify == Verify::all)
      loaded.tracked.emplace(std::move(recording));
    else
      loaded.planned.emplace(std::move(recording));
    recordings.push_back(std::move(loaded));
  }
  for (std::size_t i = 0; i < recordings.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (recordings[i].info.id == recordings[j].info.id)
        throw UsageError("sweep: recording given twice: " + spec.recordings[i].string());
  return recordings;
}

}  // namespace

void verify_recordings(Sweep& s) {
  if (s.verified) return;
  std::vector<Loaded> checked = open_recordings(s.spec, Verify::all);
  for (std::size_t i = 0; i < checked.size(); ++i)
    if (checked[i].info.id != s.recordings[i].info.id)
      throw InputError(s.spec.recordings[i], "scans", "changed while the sweep was planned");
  s.recordings = std::move(checked);
  s.verified = true;
}

namespace {

Plan plan_of(const SweepSpec& spec, const std::vector<Loaded>& recordings,
             const std::string& code) {
  std::vector<RecordingInfo> infos;
  for (const Loaded& r : recordings) infos.push_back(r.info);
  return make_plan(spec, infos, code.empty() ? code_id() : code);
}

// 2. The result folder: leftovers of a killed process removed, manifest and recordings written.
void prepare_store(const Sweep& s) {
  std::filesystem::create_directories(s.store.dir() / "runs");
  std::filesystem::create_directories(s.store.dir() / "timing");
  s.store.remove_partials();
  ResultStore::write_json(s.store.manifest_path(), manifest(s.spec, s.plan));
  for (const Loaded& r : s.recordings)
    ResultStore::write_streamed(s.store.recording_path(r.info.id), [&](std::ostream& out) {
      write_recording_record(out, r.info, r.recording());
    });
}

// 3. What is left to do, per group of this shard.
void find_todo(Sweep& s) {
  s.todo.assign(s.plan.groups.size(), {});
  for (std::size_t g = 0; g < s.plan.groups.size(); ++g) {
    if (!in_shard(g, s.options.shard)) continue;
    s.groups.push_back(g);
    for (std::size_t c : s.plan.groups[g].members) {
      ++s.outcome.in_shard;
      if (s.store.has_run(s.plan.combinations[c].hash))
        ++s.outcome.skipped;
      else
        s.todo[g].push_back(c);
    }
  }
}

std::size_t plan_group_of(const Plan& plan, std::size_t combination) {
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    const auto& m = plan.groups[g].members;
    if (std::find(m.begin(), m.end(), combination) != m.end()) return g;
  }
  throw std::logic_error("combination in no group");
}

// Loud on purpose: these numbers were not produced by the code that reports them.
void report_reuse(std::ostream& log, const Plan& plan, const std::vector<ReusedRun>& reused) {
  if (reused.empty()) return;
  std::map<std::string, std::size_t> per_code;
  for (const ReusedRun& r : reused) ++per_code[r.from_code];
  log << "\nWARNING: results reused from other code: " << reused.size()
      << " results were NOT computed by this code (" << plan.code << ") but taken from:\n";
  for (const auto& [code, count] : per_code) log << "  code " << code << ": " << count << " runs\n";
  for (const ReusedRun& r : reused) {
    const Combination& c = plan.combinations[r.combination];
    log << "  reused " << c.hash << " (" << to_string(c.config.filter)
        << " N=" << c.config.integration.scan_count().label() << " "
        << mode_name(c.config.integration.sliding) << " " << c.config.backend
        << " r=" << c.config.radius_m << ") from code " << r.from_code << "\n";
  }
}

// 4. (reuse_other_code only) Results of other code taken for what is left.
void take_reused(Sweep& s) {
  std::vector<std::size_t> wanted;
  for (const auto& t : s.todo) wanted.insert(wanted.end(), t.begin(), t.end());
  s.outcome.reused = reuse_other_code(s.store, s.plan, wanted);
  for (const ReusedRun& r : s.outcome.reused) {
    auto& t = s.todo[plan_group_of(s.plan, r.combination)];
    t.erase(std::find(t.begin(), t.end(), r.combination));
  }
  report_reuse(s.log, s.plan, s.outcome.reused);
}

// 6. The timing pass.

void time_group(const Sweep& s, const Group& group, const nlohmann::json& conditions) {
  const Loaded& rec = s.recording_of(group);
  const SweepOptions& o = s.options;
  const Combination& timed = s.plan.combinations[group.members.front()];
  const TrackerConfig& config = timed.config;
  // A short probe (which doubles as warm-up) sizes the measured prefix to the time budget. A
  // --timing-frames below the probe's length caps the probe too (and keeps clamp's bounds in
  // order).
  const std::size_t fewest = std::min(o.timing_min_frames, o.timing_max_frames);
  auto frames = track(prefix(rec.scans(), group, fewest), rec.start(), config);
  double per_frame = 0;
  for (const FrameResult& f : frames) per_frame += f.integrate_s + f.search_s + f.filter_s;
  per_frame /= std::max<std::size_t>(frames.size(), 1);
  const auto wanted = static_cast<std::size_t>(o.timing_budget_s / std::max(per_frame, 1e-7));
  const std::size_t count = std::clamp(wanted, fewest, o.timing_max_frames);
  if (count > frames.size()) frames = track(prefix(rec.scans(), group, count), rec.start(), config);
  ResultStore::write_json(s.store.timing_path(group.hash),
                          timing_record(group, rec.info, timed, frames.size(),
                                        latency_stats(frames), s.plan.code, conditions));
}

void timing_pass(Sweep& s) {
  const auto t1 = Clock::now();
  // An all-targets sweep has no latency to time: its runs share no window stream with a filter.
  if (s.options.timing && !s.spec.all_targets && !stop_requested(s.options)) {
    const SweepOptions& o = s.options;
    const nlohmann::json conditions =
        timing_conditions(o.timing_min_frames, o.timing_max_frames, o.timing_budget_s);
    std::vector<std::size_t> untimed;
    for (std::size_t g : s.groups)
      if (!s.store.has_timing(s.plan.groups[g].hash, conditions)) untimed.push_back(g);
    if (!untimed.empty()) verify_recordings(s);
    Progress progress(s.log, s.options.progress, "timing", untimed.size());
    // One thread, outside the arena: nothing else of ours runs while a frame is timed.
    for (std::size_t g : untimed) {
      if (stop_requested(s.options)) break;
      time_group(s, s.plan.groups[g], conditions);
      ++s.outcome.timed;
      progress.advance();
    }
    progress.finish();
  }
  s.outcome.timing_s = since(t1);
  if (stop_requested(s.options)) s.outcome.interrupted = true;
}

// 7. timing/sweep-info.json: the machine and this session.
std::string exact_backends_method(const SweepOptions& o) {
  if (o.exact_backends == ExactBackends::run) return "run in full";
  if (o.verify_frames == kVerifyAllFrames)
    return "shared: brute-force results after a frame-by-frame check of every frame";
  return "shared: brute-force results after a frame-by-frame check over the first " +
         std::to_string(o.verify_frames) + " frames";
}

std::string fast_path_method(const SweepOptions& o) {
  if (o.exact_backends == ExactBackends::run) return "run in full";
  const std::string checked = o.verify_frames == kVerifyAllFrames
                                  ? "every frame"
                                  : "the first " + std::to_string(o.verify_frames) + " frames";
  return "replayed by the backend's fast path (the same computation, docs/search.md) after a "
         "frame-by-frame check against the backend itself over " +
         checked;
}

nlohmann::json sweep_info(const Sweep& s, int threads) {
  const SweepOptions& o = s.options;
  const SweepOutcome& outcome = s.outcome;
  nlohmann::json info = machine_info();
  info["threads"] = threads;
  info["shard"] = std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count);
  info["combinations_in_shard"] = outcome.in_shard;
  info["skipped"] = outcome.skipped;
  info["ran"] = outcome.ran;
  info["accuracy_pass_s"] = outcome.accuracy_s;
  info["timing_pass_s"] = outcome.timing_s;
  info["interrupted"] = outcome.interrupted;
  info["exact_backends"] = exact_backends_method(o);
  info["exact_groups_shared"] = outcome.shared;
  info["code"] = s.plan.code;
  nlohmann::json reused = nlohmann::json::array();
  for (const ReusedRun& r : outcome.reused)
    reused.push_back({{"run", s.plan.combinations[r.combination].hash}, {"code", r.from_code}});
  info["reused_from_other_code"] = reused;
  info["exact_groups_diverged"] = outcome.diverged;
  info["approximate_backends"] = fast_path_method(o);
  info["fast_path_groups"] = outcome.fast;
  info["fast_path_groups_diverged"] = outcome.fast_diverged;
  info["timing_method"] =
      "latency from a single-threaded pass after the parallel accuracy pass (at most " +
      std::to_string(o.timing_max_frames) + " frames, about " + std::to_string(o.timing_budget_s) +
      " s per (recording, N, mode, backend))";
  return info;
}

}  // namespace
}  // namespace sweep

SweepOutcome run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  using namespace sweep;  // its phases
  validate(spec);
  const int threads =
      options.threads > 0 ? options.threads : static_cast<int>(tbb::info::default_concurrency());
  std::vector<Loaded> recordings = open_recordings(spec, Verify::lazy);
  Plan plan = plan_of(spec, recordings, options.code);
  Sweep s{spec,
          options,
          options.log ? *options.log : std::cerr,
          std::move(recordings),
          std::move(plan),
          ResultStore(options.out_dir),
          {},
          {},
          {}};
  if (spec.all_targets) check_all_targets_recordings(s);
  prepare_store(s);
  find_todo(s);
  if (options.reuse_other_code) take_reused(s);
  if (spec.all_targets)
    all_targets_pass(s, threads);
  else
    accuracy_pass(s, threads);
  timing_pass(s);
  ResultStore::write_json(s.store.info_path(), sweep_info(s, threads));
  s.outcome.plan = std::move(s.plan);
  return std::move(s.outcome);
}

}  // namespace uavtrack::engine
