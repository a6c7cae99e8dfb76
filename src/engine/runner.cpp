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

// Everything a sweep's phases share, owned here; the phases below are run_sweep's steps.
struct Sweep {
  const SweepSpec& spec;
  const SweepOptions& options;
  std::ostream& log;
  std::vector<Loaded> recordings;
  Plan plan;
  ResultStore store;
  std::vector<std::size_t> groups;             // this shard's
  std::vector<std::vector<std::size_t>> todo;  // per plan group: combinations left to run
  SweepOutcome outcome;

  const Loaded& recording_of(const Group& g) const { return recordings[g.recording]; }
  bool shares_reference(const Group& g) const {  // run as brute force's, after a check
    // An adaptive group's frames are its own: no window stream to share with other backends.
    return options.exact_backends == ExactBackends::share && g.backend != kReferenceBackend &&
           g.scans_per_frame != kAdaptiveScans && search_backend(g.backend).exact;
  }
  bool uses_fast_path(const Group& g) const {  // replayed by its fast path, after a check
    return options.exact_backends == ExactBackends::share && search_backend(g.backend).make_fast;
  }
};

// 1. Every recording opened once, shared read-only by every task: the scans are its returns,
// views into its memory map or, when it keeps no-return shots, into one cleaned copy.
std::vector<Loaded> open_recordings(const SweepSpec& spec) {
  std::vector<Loaded> recordings;
  for (const auto& path : spec.recordings) {
    Recording recording = Recording::open(path);
    if (recording.ground_truth().empty())
      throw InputError(path, "groundtruth.tum", "a sweep needs the recording's ground truth");
    RecordingInfo info = describe(recording);
    recordings.push_back({TrackableRecording(std::move(recording)), std::move(info)});
  }
  for (std::size_t i = 0; i < recordings.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (recordings[i].info.id == recordings[j].info.id)
        throw UsageError("sweep: recording given twice: " + spec.recordings[i].string());
  return recordings;
}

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
      write_recording_record(out, r.info, r.tracked.recording());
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
        << " N=" << scans_label(scans_of(c.config)) << " "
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

// 5. The accuracy pass.

// The scans covering the first `frames` frames of a window stream.
std::span<const ScanView> prefix(std::span<const ScanView> scans, const Group& g,
                                 std::size_t frames) {
  if (g.scans_per_frame ==
      kAdaptiveScans) {  // frames of state-dependent length: enough for the longest
    const auto longest = static_cast<std::size_t>(kMaxAdaptiveScans);
    return frames >= scans.size() / longest ? scans : scans.first(frames * longest);
  }
  const WindowStream stream(scans, g.integration());
  if (frames >= stream.frame_count()) return scans;  // every frame (kVerifyAllFrames too)
  if (frames == 0) return scans.first(0);
  return scans.first(stream.first_scan(frames - 1) +
                     static_cast<std::size_t>(g.integration().window_scans()));
}

bool same_frame(const FrameResult& a, const FrameResult& b) {
  return a.stamp_s == b.stamp_s && a.estimate == b.estimate && a.search_centre == b.search_centre &&
         a.detected == b.detected && a.points == b.points && a.tracked == b.tracked &&
         a.predicted == b.predicted;
}

// The first frame where `check` (a prefix run) differs from `reference`, if any.
std::optional<std::size_t> first_difference(const std::vector<FrameResults>& check,
                                            const std::vector<TrackedRun>& reference) {
  for (std::size_t k = 0; k < check.size(); ++k)
    for (std::size_t i = 0; i < check[k].size(); ++i)
      if (i >= reference[k].frames.size() || !same_frame(check[k][i], reference[k].frames[i]))
        return i;
  return std::nullopt;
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
  const double per_frame = g.sliding ? g.scans_per_frame : 1.0;
  return per_frame * (shared ? 0.5 : g.backend == kReferenceBackend ? 0.2 : 1.0);
}

std::vector<Task> make_tasks(const Sweep& s) {
  std::vector<Task> tasks;
  std::map<std::tuple<std::size_t, int, bool, int>, std::size_t> shared;  // stream -> task
  const auto stream = [](const Group& g) {
    return std::make_tuple(g.recording, g.scans_per_frame, g.sliding, g.extra_scans);
  };
  for (std::size_t g : s.groups) {
    const Group& group = s.plan.groups[g];
    if (!s.shares_reference(group) || s.todo[g].empty()) continue;
    const auto [it, added] = shared.try_emplace(stream(group), tasks.size());
    if (added) tasks.push_back({std::nullopt, std::nullopt, {}, task_cost(group, true)});
    tasks[it->second].exact.push_back(g);
  }
  for (std::size_t g : s.groups) {
    const Group& group = s.plan.groups[g];
    if (s.todo[g].empty() || s.shares_reference(group)) continue;
    const auto it = shared.find(stream(group));
    if (group.backend == kReferenceBackend && it != shared.end())
      tasks[it->second].brute = g;
    else
      tasks.push_back({g, std::nullopt, {}, task_cost(group, false)});
  }
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const Task& a, const Task& b) { return a.cost > b.cost; });
  return tasks;
}

// What the ETA needs of each task: its kind and the scheduler's cost guess.
std::vector<EtaTask> eta_tasks(const Plan& plan, const std::vector<Task>& tasks) {
  std::vector<EtaTask> out;
  for (const Task& t : tasks) {
    const Group& g = plan.groups[t.group ? *t.group : t.exact.front()];
    out.push_back({t.group ? g.backend : "brute+exact", g.scans_per_frame, g.sliding, t.cost});
  }
  return out;
}

// Runs the tasks in parallel; every finished combination is written to runs/<hash>.json at once.
class AccuracyPass {
 public:
  AccuracyPass(Sweep& sweep, std::size_t pending)
      : s_(sweep), progress_(sweep.log, sweep.options.progress, "accuracy", pending) {}

  void run(const std::vector<Task>& tasks, int threads) {
    progress_.plan_tasks(eta_tasks(s_.plan, tasks), threads);
    std::atomic<std::size_t> next{0};
    tbb::task_arena arena(threads);
    arena.execute([&] {
      // Each TBB task takes the next entry of the cost-ordered queue (whatever index TBB hands
      // it), so the heavy tasks start first.
      tbb::parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t) {
        const std::size_t i = next.fetch_add(1);
        const Task& task = tasks[i];
        if (stop_requested(s_.options)) return;
        progress_.task_started(i);
        if (task.group)
          run_group(*task.group);
        else
          run_shared(task.brute, task.exact);
        progress_.task_finished(i);
      });
    });
    progress_.finish();
    s_.outcome.ran = ran_;
    s_.outcome.shared = shared_;
    s_.outcome.diverged = diverged_;
    s_.outcome.fast = fast_;
    s_.outcome.fast_diverged = fast_diverged_;
  }

 private:
  std::vector<TrackerConfig> configs(const std::vector<std::size_t>& combinations) const {
    std::vector<TrackerConfig> out;
    for (std::size_t c : combinations) out.push_back(s_.plan.combinations[c].config);
    return out;
  }

  std::vector<TrackedRun> track(const Loaded& rec, const std::vector<TrackerConfig>& configs,
                                SearchPath path = SearchPath::backend) const {
    return rec.tracked.run(configs, s_.spec.ape, s_.spec.quality, path);
  }

  void warn(const Group& group, const std::string& what, std::size_t frame) {
    std::lock_guard lock(log_mutex_);
    s_.log << "\nwarning: " << what << " at frame " << frame << " (" << group.backend
           << ", N=" << scans_label(group.scans_per_frame) << ", " << mode_name(group.sliding)
           << "); running it in full\n";
  }

  void store_run(std::size_t c, const Loaded& rec, const TrackedRun& run,
                 const FrameSource& source) {
    const Combination& combination = s_.plan.combinations[c];
    ResultStore::write_streamed(s_.store.run_path(combination.hash), [&](std::ostream& out) {
      write_run_record(out, combination, rec.info, run.frames, run.evaluation, s_.plan.code,
                       source);
    });
    ++ran_;
    if (s_.options.on_run_stored) s_.options.on_run_stored(combination);
    progress_.advance();
  }

  // One group run in full over the whole recording: by its backend's fast path when it has one
  // (the same results, see SearchBackendEntry::make_fast), checked frame by frame against the
  // backend itself over a prefix, as exact backends are against brute force.
  void run_group(std::size_t g) {
    const Group& group = s_.plan.groups[g];
    const Loaded& rec = s_.recording_of(group);
    const std::vector<TrackerConfig> todo = configs(s_.todo[g]);
    const bool fast = s_.uses_fast_path(group);
    auto runs = track(rec, todo, fast ? SearchPath::fast : SearchPath::backend);
    if (fast) {
      const auto check = uavtrack::track_group(prefix(rec.scans(), group, s_.options.verify_frames),
                                               rec.start(), todo);
      if (const std::optional<std::size_t> differs = first_difference(check, runs)) {
        ++fast_diverged_;
        warn(group, "the fast path differs from the backend", *differs);
        runs = track(rec, todo);
      } else {
        ++fast_;
      }
    }
    // The fast path computes the backend's own frames: the record says so as before.
    for (std::size_t k = 0; k < s_.todo[g].size(); ++k)
      store_run(s_.todo[g][k], rec, runs[k], {runs[k].frames.size(), 0});
  }

  // Brute force once over one window stream (recording, N, mode), then every exact backend of
  // that stream checked against it over a prefix and given its results (see runner.hpp).
  void run_shared(std::optional<std::size_t> brute_group, const std::vector<std::size_t>& exact) {
    const Group& any = s_.plan.groups[exact.front()];
    const Loaded& rec = s_.recording_of(any);
    std::vector<TrackerConfig> reference_configs = configs(any.members);
    for (TrackerConfig& c : reference_configs) c.backend = kReferenceBackend;
    const auto reference = track(rec, reference_configs);
    if (brute_group) store_from_reference(*brute_group, rec, reference, {});
    for (std::size_t g : exact) {
      if (stop_requested(s_.options)) return;
      check_against_reference(g, rec, reference_configs, reference);
    }
  }

  void check_against_reference(std::size_t g, const Loaded& rec, std::vector<TrackerConfig> own,
                               const std::vector<TrackedRun>& reference) {
    const Group& group = s_.plan.groups[g];
    for (TrackerConfig& c : own) c.backend = group.backend;
    const auto check = uavtrack::track_group(prefix(rec.scans(), group, s_.options.verify_frames),
                                             rec.start(), own);
    const std::optional<std::size_t> differs = first_difference(check, reference);
    if (!differs) {
      ++shared_;
      std::vector<std::size_t> verified;
      for (const auto& frames : check) verified.push_back(frames.size());
      store_from_reference(g, rec, reference, verified);
      return;
    }
    ++diverged_;
    warn(group, "exact backend differs from brute force", *differs);
    run_group(g);
  }

  // `verified`: per member, the frames the group's own backend computed and matched (brute
  // force's group: none, it is the reference).
  void store_from_reference(std::size_t g, const Loaded& rec,
                            const std::vector<TrackedRun>& reference,
                            const std::vector<std::size_t>& verified) {
    const Group& group = s_.plan.groups[g];
    const std::vector<std::size_t>& todo = s_.todo[g];
    for (std::size_t k = 0; k < group.members.size(); ++k) {
      const std::size_t c = group.members[k];
      if (std::find(todo.begin(), todo.end(), c) == todo.end()) continue;
      const FrameSource source = verified.empty() ? FrameSource{reference[k].frames.size(), 0}
                                                  : FrameSource{verified[k], verified[k]};
      store_run(c, rec, reference[k], source);
    }
  }

  Sweep& s_;
  Progress progress_;
  std::atomic<std::size_t> ran_{0}, shared_{0}, diverged_{0}, fast_{0}, fast_diverged_{0};
  std::mutex log_mutex_;
};

void accuracy_pass(Sweep& s, int threads) {
  const auto t0 = Clock::now();
  std::size_t pending = 0;
  for (const auto& t : s.todo) pending += t.size();
  AccuracyPass(s, pending).run(make_tasks(s), threads);
  s.outcome.accuracy_s = since(t0);
  s.outcome.interrupted =
      stop_requested(s.options) &&
      s.outcome.skipped + s.outcome.reused.size() + s.outcome.ran < s.outcome.in_shard;
}

// 6. The timing pass.

void time_group(const Sweep& s, const Group& group, const nlohmann::json& conditions) {
  const Loaded& rec = s.recording_of(group);
  const SweepOptions& o = s.options;
  const Combination& timed = s.plan.combinations[group.members.front()];
  const TrackerConfig& config = timed.config;
  // A short probe (which doubles as warm-up) sizes the measured prefix to the time budget.
  auto frames = track(prefix(rec.scans(), group, o.timing_min_frames), rec.start(), config);
  double per_frame = 0;
  for (const FrameResult& f : frames) per_frame += f.integrate_s + f.search_s + f.filter_s;
  per_frame /= std::max<std::size_t>(frames.size(), 1);
  const auto wanted = static_cast<std::size_t>(o.timing_budget_s / std::max(per_frame, 1e-7));
  const std::size_t count = std::clamp(wanted, o.timing_min_frames, o.timing_max_frames);
  if (count > frames.size()) frames = track(prefix(rec.scans(), group, count), rec.start(), config);
  ResultStore::write_json(s.store.timing_path(group.hash),
                          timing_record(group, rec.info, timed, frames.size(),
                                        latency_stats(frames), s.plan.code, conditions));
}

void timing_pass(Sweep& s) {
  const auto t1 = Clock::now();
  if (s.options.timing && !stop_requested(s.options)) {
    const SweepOptions& o = s.options;
    const nlohmann::json conditions =
        timing_conditions(o.timing_min_frames, o.timing_max_frames, o.timing_budget_s);
    std::vector<std::size_t> untimed;
    for (std::size_t g : s.groups)
      if (!s.store.has_timing(s.plan.groups[g].hash, conditions)) untimed.push_back(g);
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

SweepOutcome run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  validate(spec);
  const int threads =
      options.threads > 0 ? options.threads : static_cast<int>(tbb::info::default_concurrency());
  std::vector<Loaded> recordings = open_recordings(spec);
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
  prepare_store(s);
  find_todo(s);
  if (options.reuse_other_code) take_reused(s);
  accuracy_pass(s, threads);
  timing_pass(s);
  ResultStore::write_json(s.store.info_path(), sweep_info(s, threads));
  s.outcome.plan = std::move(s.plan);
  return std::move(s.outcome);
}

}  // namespace uavtrack::engine
