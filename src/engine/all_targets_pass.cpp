// The accuracy pass of an all-targets sweep (SweepSpec::all_targets): each planned run is one
// TBB task tracking every target of its recording at once (eval/all_targets.hpp) and storing
// its multi-target metrics in runs/<hash>.json. There is no window stream to share (the
// multi-target tracker learns its own scene per run) and no timing pass.
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>

#include "sweep_phases.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/eval/all_targets.hpp"
#include "uavtrack/eval/mot_metrics.hpp"

namespace uavtrack::engine::sweep {
namespace {

// Per confirmed track: its lifecycle and how much it saw (run --all-targets' tracks.csv).
nlohmann::json track_table(const MultiTargetRun& run) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TargetTrack& t : run.tracks)
    rows.push_back({{"id", t.id},
                    {"born_s", t.born_s},
                    {"confirmed_s", t.confirmed_s},
                    {"ended_s", t.ended_s},
                    {"end", to_string(t.end)},
                    {"outputs", t.stamps_s.size()},
                    {"detections", t.detections},
                    {"points", t.points}});
  return rows;
}

// runs/<hash>.json of an all-targets run: its key's parts, then the metrics (the headline
// figures in "summary", every TrackEval field in "metrics") and the track table. No wall times.
nlohmann::json all_targets_record(const Combination& c, const RecordingInfo& recording,
                                  const AllTargetsEvaluation& e, const SweepSpec& spec,
                                  const std::string& code) {
  nlohmann::json record = {{"hash", c.hash},
                           {"identity", c.identity},
                           {"code", code},
                           {"kind", "all_targets"},
                           {"recording", recording.id},
                           {"filter", to_string(c.config.filter)},
                           {"scans", json_io::write(c.config.integration.scan_count())},
                           {"mode", mode_name(c.config.integration.sliding)},
                           {"config", to_json(c.config)},
                           {"lifecycle", lifecycle_json(spec.lifecycle)},
                           {"starts_known", true},
                           {"targets", e.targets.names},
                           {"frames", e.run.frame_stamps_s.size()},
                           {"tracks", e.run.tracks.size()},
                           {"tentative_dropped", e.run.tentative_dropped},
                           {"summary", mot_summary(e.metrics)},
                           {"metrics", to_json(e.metrics)},
                           {"track_table", track_table(e.run)}};
  if (!c.tracker.empty()) record["tracker"] = c.tracker;
  return record;
}

// Sliding windows over many scans cost the most: they start first (the order changes no result).
double cost(const Group& g) {
  return g.sliding ? g.scans_per_frame.n() : 1.0;
}

}  // namespace

void check_all_targets_recordings(const Sweep& s) {
  for (std::size_t r = 0; r < s.recordings.size(); ++r) {
    const std::size_t targets = mot_targets(s.recordings[r].recording()).names.size();
    if (targets < 2)
      throw InputError(s.spec.recordings[r], "targets",
                       "an all-targets sweep needs a recording with two targets or more "
                       "(recording.json targets, each with its ground truth); this one has " +
                           std::to_string(targets) + ": sweep it without --all-targets");
  }
}

void all_targets_pass(Sweep& s, int threads) {
  const auto t0 = Clock::now();
  std::vector<std::size_t> todo;  // plan groups with their run left to do
  for (std::size_t g : s.groups)
    if (!s.todo[g].empty()) todo.push_back(g);
  std::stable_sort(todo.begin(), todo.end(), [&](std::size_t a, std::size_t b) {
    return cost(s.plan.groups[a]) > cost(s.plan.groups[b]);
  });
  if (!todo.empty()) verify_recordings(s);
  Progress progress(s.log, s.options.progress, "all targets", todo.size());
  std::vector<EtaTask> eta;
  for (std::size_t g : todo) {
    const Group& group = s.plan.groups[g];
    eta.push_back({"all-targets", group.scans_per_frame.n(), group.sliding, cost(group)});
  }
  progress.plan_tasks(eta, threads);
  std::atomic<std::size_t> next{0}, ran{0};
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t) {
      const std::size_t i = next.fetch_add(1);
      if (stop_requested(s.options)) return;
      progress.task_started(i);
      const Group& group = s.plan.groups[todo[i]];
      const Loaded& rec = s.recording_of(group);
      const Combination& c = s.plan.combinations[group.members.front()];
      const AllTargetsEvaluation e = evaluate_all_targets(*rec.tracked, c.config, s.spec.lifecycle);
      ResultStore::write_json(s.store.run_path(c.hash),
                              all_targets_record(c, rec.info, e, s.spec, s.plan.code), false);
      ++ran;
      if (s.options.on_run_stored) s.options.on_run_stored(c);
      progress.advance();
      progress.task_finished(i);
    });
  });
  progress.finish();
  s.outcome.ran = ran;
  s.outcome.accuracy_s = since(t0);
  s.outcome.interrupted = stop_requested(s.options) &&
                          s.outcome.skipped + s.outcome.reused.size() + s.outcome.ran <
                              s.outcome.in_shard;
}

}  // namespace uavtrack::engine::sweep
