#pragma once
// Runs a sweep into a ResultStore folder:
//  1. accuracy pass: every (recording, N, mode, backend) group is one TBB task running
//     track_group() over the shared, memory-mapped recording, so a window is built once for all
//     filters and radii; each finished combination is written to runs/<hash>.json at once;
//  2. timing pass: afterwards, single-threaded, one tracker per group over a bounded prefix of
//     the recording, so no other task competes for the core, the caches or memory bandwidth
//     while latency is measured.
// Exact backends return the brute-force point set by contract (search layer: in_ball() is the
// final test, the sums are fixed-point), so their tracking results equal the brute-force
// ones bit for bit. With ExactBackends::share (the default) an exact backend's group is run over
// a prefix of `verify_frames` frames only, checked frame by frame against brute force, and then
// given brute force's full results (run in full instead if anything differs); its latency still
// comes from its own timing pass. The results are the same either way; each run file says how
// many of its frames its own backend computed and how many were compared with brute force
// (frames.computed_by_backend, frames.compared_with_brute).
// The same option replays a backend that has a fast path (SearchBackendEntry::make_fast: the
// approximate ones) through it in the accuracy pass, after the same frame-by-frame check
// against the backend itself over `verify_frames` frames (run in full by the backend if
// anything differs); the timing pass always runs the backend. The fast path is the backend's
// computation by another route, so its run files say its frames were computed by the backend.
// Finished work of the same code (see code_id.hpp: it is part of every hash) is skipped on a
// re-run, results of other code are recomputed unless `reuse_other_code` says otherwise; a stop
// request lets running tasks finish (each is one group), starts nothing new and returns
// `interrupted`.
#include <atomic>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <limits>

#include "uavtrack/engine/plan.hpp"
#include "uavtrack/engine/progress.hpp"
#include "uavtrack/engine/reuse.hpp"

namespace uavtrack::engine {

enum class ExactBackends { share, run };
/// verify_frames: check an exact backend against brute force over the whole recording.
inline constexpr std::size_t kVerifyAllFrames = std::numeric_limits<std::size_t>::max();

struct SweepOptions {
  std::filesystem::path out_dir;
  int threads = 0;  // 0: every core
  Shard shard;
  ProgressMode progress = ProgressMode::automatic;
  std::ostream* log = nullptr;              // progress and summary lines; default std::cerr
  const std::atomic<bool>* stop = nullptr;  // e.g. set by a SIGINT handler
  std::function<void(const Combination&)> on_run_stored;  // after each runs/<hash>.json
  std::string code;                                       // empty: code_id() of this binary
  bool reuse_other_code = false;  // take results of other code for this code's (see reuse.hpp)
  ExactBackends exact_backends = ExactBackends::share;
  std::size_t verify_frames = 100;  // frames of an exact backend checked against brute force
  bool timing = true;
  std::size_t timing_max_frames = 300;  // per group
  std::size_t timing_min_frames = 20;
  double timing_budget_s = 0.25;  // per group: fewer frames for slow backends
};

struct SweepOutcome {
  Plan plan;
  std::size_t in_shard = 0;       // combinations of this shard
  std::size_t skipped = 0;        // already finished (by this code) before this session
  std::vector<ReusedRun> reused;  // taken from other code (reuse_other_code only)
  std::size_t ran = 0;            // finished in this session
  std::size_t timed = 0;          // groups timed in this session
  std::size_t shared = 0;         // exact-backend groups given brute force's verified results
  std::size_t diverged = 0;  // exact-backend groups that differed from brute force (run in full)
  std::size_t fast = 0;           // groups replayed by their backend's fast path
  std::size_t fast_diverged = 0;  // fast paths that differed from their backend (run in full)
  bool interrupted = false;
  double accuracy_s = 0, timing_s = 0;  // wall time of each pass in this session
};

SweepOutcome run_sweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace uavtrack::engine
