#pragma once
// What run_sweep's phases share (runner.cpp: the set-up, the timing pass, the session's info;
// accuracy_pass.cpp: the accuracy pass).
#include <atomic>
#include <chrono>
#include <iosfwd>
#include <optional>
#include <span>
#include <vector>

#include "uavtrack/engine/plan.hpp"
#include "uavtrack/engine/runner.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/eval/trackable_recording.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack::engine::sweep {

using Clock = std::chrono::steady_clock;

inline double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A recording opened once and shared read-only by every task: the scans are its returns, views
// into its memory map or, when it keeps no-return shots, into one cleaned copy. Planning needs
// only the recording (its index and metadata); the returns, a pass over every point, are made
// by verify_recordings, when there is work to do.
struct Loaded {
  RecordingInfo info;
  std::optional<Recording> planned;           // before verify_recordings
  std::optional<TrackableRecording> tracked;  // after it

  const Recording& recording() const { return tracked ? tracked->recording() : *planned; }
  std::span<const ScanView> scans() const { return tracked.value().scans(); }
  const TrackStart& start() const { return tracked.value().start(); }
};

inline bool stop_requested(const SweepOptions& o) {
  return o.stop && o.stop->load(std::memory_order_relaxed);
}

// Everything a sweep's phases share, owned by run_sweep; the phases are its steps.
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
  bool verified = false;  // the recordings' payloads checked (verify_recordings)

  const Loaded& recording_of(const Group& g) const { return recordings[g.recording]; }
  bool shares_reference(const Group& g) const {  // run as brute force's, after a check
    // An adaptive group's frames are its own: no window stream to share with other backends.
    return options.exact_backends == ExactBackends::share && g.backend != kReferenceBackend &&
           !g.scans_per_frame.is_adaptive() && search_backend(g.backend).exact;
  }
  bool uses_fast_path(const Group& g) const {  // replayed by its fast path, after a check
    return options.exact_backends == ExactBackends::share && search_backend(g.backend).make_fast;
  }
};

/// The scans covering the first `frames` frames of a window stream (all of them for more).
std::span<const ScanView> prefix(std::span<const ScanView> scans, const Group& g,
                                 std::size_t frames);

/// Before the first pass that reads scans: every recording opened again with every block's
/// checksum and coordinates checked (planned from a lazy open, a sweep with nothing left to do
/// never reads its gigabytes of scans). InputError when one changed since it was planned.
void verify_recordings(Sweep& s);

/// 5. Runs every task of this shard's groups in parallel, each finished combination written to
/// runs/<hash>.json at once; sets the outcome's counts, accuracy_s and interrupted.
void accuracy_pass(Sweep& s, int threads);

/// An all-targets sweep's: InputError naming the first recording with fewer than two targets
/// (each with a ground truth), before anything is written.
void check_all_targets_recordings(const Sweep& s);
/// 5'. An all-targets sweep's pass instead of accuracy_pass: each planned run one task, tracking
/// every target of its recording, stored in runs/<hash>.json at once; the same outcome fields.
void all_targets_pass(Sweep& s, int threads);

}  // namespace uavtrack::engine::sweep
