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

namespace uavtrack::engine::sweep {

std::span<const ScanView> prefix(std::span<const ScanView> scans, const Group& g,
                                 std::size_t frames) {
  if (g.scans_per_frame.is_adaptive()) {  // frames of state-dependent length: the longest's
    const auto longest = static_cast<std::size_t>(kMaxAdaptiveScans);
    return frames >= scans.size() / longest ? scans : scans.first(frames * longest);
  }
  const WindowStream stream(scans, g.integration());
  if (frames >= stream.frame_count()) return scans;  // every frame (kVerifyAllFrames too)
  if (frames == 0) return scans.first(0);
  return scans.first(stream.first_scan(frames - 1) +
                     static_cast<std::size_t>(g.integration().window_scans()));
}

namespace {

// 5. The accuracy pass.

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
  const double per_frame = g.sliding ? g.scans_per_frame.n() : 1.0;
  return per_frame * (shared ? 0.5 : g.backend == kReferenceBackend ? 0.2 : 1.0);
}

std::vector<Task> make_tasks(const Sweep& s) {
  std::vector<Task> tasks;
  std::map<std::tuple<std::size_t, ScanCount, bool, int>, std::size_t> shared;  // stream -> task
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
    out.push_back({t.group ? g.backend : "brute+exact", g.scans_per_frame.n(), g.sliding, t.cost});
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
    return rec.tracked->run(configs, s_.spec.ape, s_.spec.quality, path);
  }

  void warn(const Group& group, const std::string& what, std::size_t frame) {
    std::lock_guard lock(log_mutex_);
    s_.log << "\nwarning: " << what << " at frame " << frame << " (" << group.backend
           << ", N=" << group.scans_per_frame.label() << ", " << mode_name(group.sliding)
           << "); running it in full\n";
  }

  void store_run(std::size_t c, const Loaded& rec, const TrackedRun& run,
                 const FrameSource& source) {
    const Combination& combination = s_.plan.combinations[c];
    s_.store.write_run(combination.hash, [&](std::ostream& out) {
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

}  // namespace

void accuracy_pass(Sweep& s, int threads) {
  const auto t0 = Clock::now();
  std::size_t pending = 0;
  for (const auto& t : s.todo) pending += t.size();
  if (pending > 0) verify_recordings(s);  // before any task takes a view of the scans
  AccuracyPass(s, pending).run(make_tasks(s), threads);
  s.outcome.accuracy_s = since(t0);
  s.outcome.interrupted =
      stop_requested(s.options) &&
      s.outcome.skipped + s.outcome.reused.size() + s.outcome.ran < s.outcome.in_shard;
}

}  // namespace uavtrack::engine::sweep
