#include "uavtrack/engine/runner.hpp"

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <tuple>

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
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A recording opened once and shared read-only by every task: the scans are its returns, views
// into its memory map or, when it keeps no-return shots, into one cleaned copy.
struct Loaded {
  TrackableRecording tracked;
  RecordingInfo info;

  std::span<const ScanView> scans() const { return tracked.scans(); }
  const TrackStart& start() const { return tracked.start(); }
};

bool stop_requested(const SweepOptions& o) {
  return o.stop && o.stop->load(std::memory_order_relaxed);
}

struct Context {
  const Plan& plan;
  const SweepSpec& spec;
  const std::vector<Loaded>& recordings;
  const ResultStore& store;
  const SweepOptions& options;
  const std::vector<std::vector<std::size_t>>& todo;  // per group: combinations left to run
  Progress& progress;
  std::atomic<std::size_t>& ran;
  std::atomic<std::size_t>& shared;
  std::atomic<std::size_t>& diverged;
  std::mutex& log_mutex;
  std::ostream& log;

  std::vector<TrackedRun> run(const Loaded& rec, const std::vector<TrackerConfig>& configs) const {
    return rec.tracked.run(configs, spec.ape, spec.quality);
  }

  void store_run(const Combination& combination, const Loaded& rec,
                 const std::vector<FrameResult>& frames, const RunEvaluation& evaluation,
                 const FrameSource& source) const {
    ResultStore::write_json(
        store.run_path(combination.hash),
        run_record(combination, rec.info, frames, evaluation, plan.code, source), false);
    ++ran;
    if (options.on_run_stored) options.on_run_stored(combination);
    progress.advance();
  }
};

// One group run in full over the whole recording.
void run_group(const Context& ctx, std::size_t g) {
  const Group& group = ctx.plan.groups[g];
  const Loaded& rec = ctx.recordings[group.recording];
  std::vector<TrackerConfig> configs;
  for (std::size_t c : ctx.todo[g]) configs.push_back(ctx.plan.combinations[c].config);
  const auto runs = ctx.run(rec, configs);
  for (std::size_t k = 0; k < ctx.todo[g].size(); ++k)
    ctx.store_run(ctx.plan.combinations[ctx.todo[g][k]], rec, runs[k].frames, runs[k].evaluation,
                  {runs[k].frames.size(), 0});
}

// The scans covering the first `frames` frames of a window stream.
std::span<const ScanView> prefix(std::span<const ScanView> scans, const Group& g,
                                 std::size_t frames) {
  if (g.scans == kAdaptiveScans) {  // frames of state-dependent length: enough for the longest
    const auto longest = static_cast<std::size_t>(kMaxAdaptiveScans);
    return frames >= scans.size() / longest ? scans : scans.first(frames * longest);
  }
  const WindowStream stream(scans, {g.scans, g.sliding});
  if (frames >= stream.frame_count()) return scans;  // every frame (kVerifyAllFrames too)
  if (frames == 0) return scans.first(0);
  return scans.first(stream.first_scan(frames - 1) + static_cast<std::size_t>(g.scans));
}

bool same_frame(const FrameResult& a, const FrameResult& b) {
  return a.stamp_s == b.stamp_s && a.estimate == b.estimate && a.search_centre == b.search_centre &&
         a.detected == b.detected && a.points == b.points && a.tracked == b.tracked;
}

// Brute force once over one window stream (recording, N, mode), then every exact backend of
// that stream checked against it over a prefix and given its results (see runner.hpp).
void run_shared(const Context& ctx, std::optional<std::size_t> brute_group,
                const std::vector<std::size_t>& exact_groups) {
  const Group& any = ctx.plan.groups[exact_groups.front()];
  const Loaded& rec = ctx.recordings[any.recording];
  std::vector<TrackerConfig> configs;
  for (std::size_t m : any.members) {
    configs.push_back(ctx.plan.combinations[m].config);
    configs.back().backend = "brute";
  }
  const auto reference = ctx.run(rec, configs);

  // `verified`: per member, the frames the group's own backend computed and matched (brute
  // force's group: none, it is the reference).
  auto store_from_reference = [&](std::size_t g, const std::vector<std::size_t>& verified) {
    const Group& group = ctx.plan.groups[g];
    for (std::size_t k = 0; k < group.members.size(); ++k) {
      const std::size_t c = group.members[k];
      if (std::find(ctx.todo[g].begin(), ctx.todo[g].end(), c) == ctx.todo[g].end()) continue;
      const FrameSource source = verified.empty() ? FrameSource{reference[k].frames.size(), 0}
                                                  : FrameSource{verified[k], verified[k]};
      ctx.store_run(ctx.plan.combinations[c], rec, reference[k].frames, reference[k].evaluation,
                    source);
    }
  };
  if (brute_group && !ctx.todo[*brute_group].empty()) store_from_reference(*brute_group, {});

  for (std::size_t g : exact_groups) {
    if (stop_requested(ctx.options)) return;
    const Group& group = ctx.plan.groups[g];
    std::vector<TrackerConfig> own = configs;
    for (TrackerConfig& c : own) c.backend = group.backend;
    const auto check =
        track_group(prefix(rec.scans(), group, ctx.options.verify_frames), rec.start(), own);
    std::optional<std::size_t> differs;
    for (std::size_t k = 0; k < check.size() && !differs; ++k)
      for (std::size_t i = 0; i < check[k].size(); ++i)
        if (i >= reference[k].frames.size() || !same_frame(check[k][i], reference[k].frames[i])) {
          differs = i;
          break;
        }
    if (!differs) {
      ++ctx.shared;
      std::vector<std::size_t> verified;
      for (const auto& frames : check) verified.push_back(frames.size());
      store_from_reference(g, verified);
      continue;
    }
    ++ctx.diverged;
    {
      std::lock_guard lock(ctx.log_mutex);
      ctx.log << "\nwarning: exact backend " << group.backend << " differs from brute force at "
              << "frame " << *differs << " (N=" << scans_label(group.scans) << ", " << mode_name(group.sliding)
              << "); running it in full\n";
    }
    run_group(ctx, g);
  }
}

// One task of the accuracy pass: a group run in full, or a window stream shared by brute force
// and the exact backends.
struct Task {
  std::optional<std::size_t> group;  // run in full
  std::optional<std::size_t> brute;  // shared: brute force's group, when in this shard
  std::vector<std::size_t> exact;    // shared: the exact backends' groups
  double cost = 0;                   // for scheduling only
};

// Costliest tasks first (sliding over large windows), so two cores do not end the sweep with
// one long task running alone. Only the order changes, never a result.
double task_cost(const Group& g, bool shared) {
  const double per_frame = g.sliding ? g.scans : 1.0;
  return per_frame * (shared ? 0.5 : g.backend == "brute" ? 0.2 : 1.0);
}

std::vector<Task> make_tasks(const Plan& plan, const std::vector<std::size_t>& groups,
                             const std::vector<std::vector<std::size_t>>& todo,
                             const SweepOptions& options) {
  std::vector<Task> tasks;
  std::map<std::tuple<std::size_t, int, bool>, std::size_t> shared;  // stream -> task
  auto exact = [](const std::string& backend) { return make_search(backend)->exact(); };
  for (std::size_t g : groups) {
    const Group& group = plan.groups[g];
    // An adaptive group's frames are its own: no window stream to share with other backends.
    const bool share = options.exact_backends == ExactBackends::share && group.backend != "brute" &&
                       group.scans != kAdaptiveScans && exact(group.backend);
    if (!share) continue;
    if (todo[g].empty()) continue;
    const auto key = std::make_tuple(group.recording, group.scans, group.sliding);
    if (!shared.count(key)) {
      shared[key] = tasks.size();
      tasks.push_back({std::nullopt, std::nullopt, {}, task_cost(group, true)});
    }
    tasks[shared[key]].exact.push_back(g);
  }
  for (std::size_t g : groups) {
    const Group& group = plan.groups[g];
    if (todo[g].empty()) continue;
    const auto key = std::make_tuple(group.recording, group.scans, group.sliding);
    if (group.backend == "brute" && shared.count(key)) {
      tasks[shared[key]].brute = g;
      continue;
    }
    const bool shared_exact = options.exact_backends == ExactBackends::share &&
                              group.backend != "brute" && group.scans != kAdaptiveScans &&
                              exact(group.backend);
    if (!shared_exact) tasks.push_back({g, std::nullopt, {}, task_cost(group, false)});
  }
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const Task& a, const Task& b) { return a.cost > b.cost; });
  return tasks;
}

void time_group(const Plan& plan, const Group& group, const Loaded& rec, const ResultStore& store,
                const SweepOptions& options) {
  const TrackerConfig& config = plan.combinations[group.members.front()].config;
  // A short probe (which doubles as warm-up) sizes the measured prefix to the time budget.
  auto frames = track(prefix(rec.scans(), group, options.timing_min_frames), rec.start(), config);
  double per_frame = 0;
  for (const FrameResult& f : frames) per_frame += f.integrate_s + f.search_s + f.filter_s;
  per_frame /= std::max<std::size_t>(frames.size(), 1);
  const auto wanted = static_cast<std::size_t>(options.timing_budget_s / std::max(per_frame, 1e-7));
  const std::size_t count =
      std::clamp(wanted, options.timing_min_frames, options.timing_max_frames);
  if (count > frames.size()) frames = track(prefix(rec.scans(), group, count), rec.start(), config);
  ResultStore::write_json(
      store.timing_path(group.hash),
      timing_record(group, rec.info, config, frames.size(), latency_stats(frames), plan.code));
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
  log << "\nWARNING: --reuse-results-from-other-code: " << reused.size()
      << " results were NOT computed by this code (" << plan.code << ") but taken from:\n";
  for (const auto& [code, count] : per_code) log << "  code " << code << ": " << count << " runs\n";
  for (const ReusedRun& r : reused) {
    const Combination& c = plan.combinations[r.combination];
    log << "  reused " << c.hash << " (" << to_string(c.config.filter)
        << " N=" << scans_label(scans_of(c.config)) << " " << mode_name(c.config.integration.sliding)
        << " " << c.config.backend << " r=" << c.config.radius_m << ") from code " << r.from_code
        << "\n";
  }
}

}  // namespace

SweepOutcome run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  validate(spec);
  std::ostream& log = options.log ? *options.log : std::cerr;
  const int threads =
      options.threads > 0 ? options.threads : static_cast<int>(tbb::info::default_concurrency());

  std::vector<Loaded> recordings;
  std::vector<RecordingInfo> infos;
  for (const auto& path : spec.recordings) {
    Recording recording = Recording::open(path);
    if (recording.ground_truth().empty())
      throw InputError(path, "groundtruth.tum", "a sweep needs the recording's ground truth");
    RecordingInfo info = describe(recording);
    recordings.push_back({TrackableRecording(std::move(recording)), info});
    infos.push_back(std::move(info));
  }
  for (std::size_t i = 0; i < infos.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (infos[i].id == infos[j].id)
        throw UsageError("sweep: recording given twice: " + spec.recordings[i].string());

  SweepOutcome outcome;
  outcome.plan = make_plan(spec, infos, options.code.empty() ? code_id() : options.code);
  const Plan& plan = outcome.plan;
  const ResultStore store(options.out_dir);
  std::filesystem::create_directories(options.out_dir / "runs");
  std::filesystem::create_directories(options.out_dir / "timing");
  store.remove_partials();
  ResultStore::write_json(store.manifest_path(), manifest(spec, plan));
  for (std::size_t r = 0; r < recordings.size(); ++r)
    ResultStore::write_json(store.recording_path(infos[r].id),
                            recording_record(infos[r], recordings[r].tracked.recording()), false);

  // What is left to do, per group of this shard.
  std::vector<std::size_t> groups;
  std::vector<std::vector<std::size_t>> todo(plan.groups.size());
  std::size_t pending = 0;
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    if (!in_shard(g, options.shard)) continue;
    groups.push_back(g);
    for (std::size_t c : plan.groups[g].members) {
      ++outcome.in_shard;
      if (store.has_run(plan.combinations[c].hash))
        ++outcome.skipped;
      else
        todo[g].push_back(c);
    }
  }
  if (options.reuse_other_code) {
    std::vector<std::size_t> wanted;
    for (const auto& t : todo) wanted.insert(wanted.end(), t.begin(), t.end());
    outcome.reused = reuse_other_code(store, plan, wanted);
    for (const ReusedRun& r : outcome.reused) {
      auto& t = todo[plan_group_of(plan, r.combination)];
      t.erase(std::find(t.begin(), t.end(), r.combination));
    }
    report_reuse(log, plan, outcome.reused);
  }
  for (const auto& t : todo) pending += t.size();

  const auto t0 = Clock::now();
  std::atomic<std::size_t> ran{0}, shared{0}, diverged{0};
  {
    Progress progress(log, options.progress, "accuracy", pending);
    const std::vector<Task> tasks = make_tasks(plan, groups, todo, options);
    std::mutex log_mutex;
    const Context ctx{plan,     spec, recordings, store,    options,   todo,
                      progress, ran,  shared,     diverged, log_mutex, log};
    std::atomic<std::size_t> next{0};
    tbb::task_arena arena(threads);
    arena.execute([&] {
      // Each TBB task takes the next entry of the cost-ordered queue (whatever index TBB hands
      // it), so the heavy tasks start first.
      tbb::parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t) {
        const Task& task = tasks[next.fetch_add(1)];
        if (stop_requested(options)) return;
        if (task.group)
          run_group(ctx, *task.group);
        else
          run_shared(ctx, task.brute, task.exact);
      });
    });
    progress.finish();
  }
  outcome.shared = shared;
  outcome.diverged = diverged;
  outcome.ran = ran;
  outcome.accuracy_s = since(t0);
  outcome.interrupted = stop_requested(options) &&
                        outcome.skipped + outcome.reused.size() + outcome.ran < outcome.in_shard;

  const auto t1 = Clock::now();
  if (options.timing && !stop_requested(options)) {
    std::vector<std::size_t> untimed;
    for (std::size_t g : groups)
      if (!store.has_timing(plan.groups[g].hash)) untimed.push_back(g);
    Progress progress(log, options.progress, "timing", untimed.size());
    // One thread, outside the arena: nothing else of ours runs while a frame is timed.
    for (std::size_t g : untimed) {
      if (stop_requested(options)) break;
      const Group& group = plan.groups[g];
      time_group(plan, group, recordings[group.recording], store, options);
      ++outcome.timed;
      progress.advance();
    }
    progress.finish();
  }
  outcome.timing_s = since(t1);
  if (stop_requested(options)) outcome.interrupted = true;

  nlohmann::json info = machine_info();
  info["threads"] = threads;
  info["shard"] = std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count);
  info["combinations_in_shard"] = outcome.in_shard;
  info["skipped"] = outcome.skipped;
  info["ran"] = outcome.ran;
  info["accuracy_pass_s"] = outcome.accuracy_s;
  info["timing_pass_s"] = outcome.timing_s;
  info["interrupted"] = outcome.interrupted;
  info["exact_backends"] =
      options.exact_backends == ExactBackends::run ? "run in full"
      : options.verify_frames == kVerifyAllFrames
          ? "shared: brute-force results after a frame-by-frame check of every frame"
          : "shared: brute-force results after a frame-by-frame check over the first " +
                std::to_string(options.verify_frames) + " frames";
  info["exact_groups_shared"] = outcome.shared;
  info["code"] = plan.code;
  nlohmann::json reused = nlohmann::json::array();
  for (const ReusedRun& r : outcome.reused)
    reused.push_back({{"run", plan.combinations[r.combination].hash}, {"code", r.from_code}});
  info["reused_from_other_code"] = reused;
  info["exact_groups_diverged"] = outcome.diverged;
  info["timing_method"] =
      "latency from a single-threaded pass after the parallel accuracy pass (at most " +
      std::to_string(options.timing_max_frames) + " frames, about " +
      std::to_string(options.timing_budget_s) + " s per (recording, N, mode, backend))";
  ResultStore::write_json(store.info_path(), info);
  return outcome;
}

}  // namespace uavtrack::engine
