#pragma once
// The JSON of one finished combination (runs/<hash>.json) and of a recording
// (recordings/<id>.json). Per-frame arrays are rounded (1 us, 10 um) to keep files small; the
// summary statistics keep full precision. No wall times: they would break byte-identity.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <vector>

#include "uavtrack/engine/plan.hpp"
#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::engine {

/// How a run's frames came about (the exact-backend shortcut, see runner.hpp): the rest of
/// its frames are brute force's.
struct FrameSource {
  std::size_t computed = 0;  // by the run's own backend
  std::size_t compared = 0;  // of those, checked frame by frame against brute force
};

/// runs/<hash>.json's JSON, compact (nlohmann's dump(), byte for byte); its per-frame arrays are
/// streamed value by value, so a long run is never held as a JSON tree or text.
/// `code`: the code id that computed it (see code_id.hpp).
void write_run_record(std::ostream& out, const Combination& combination,
                      const RecordingInfo& recording, const FrameResults& frames,
                      const RunEvaluation& evaluation, const std::string& code,
                      const FrameSource& source);

/// recordings/<id>.json's JSON, compact, the ground truth's arrays streamed.
void write_recording_record(std::ostream& out, const RecordingInfo& info,
                            const Recording& recording);

/// What a group's measured latency depends on beyond the group itself: the timing options and
/// the machine (CPU model, hardware threads, host). A timing file stands only under the same
/// (ResultStore::has_timing): a rerun with other options or elsewhere measures again.
nlohmann::json timing_conditions(std::size_t min_frames, std::size_t max_frames, double budget_s);

/// The timing file of a group: latency percentiles of the timing pass, measured under
/// `conditions` (timing_conditions). An adaptive group is one combination (its windows follow
/// its own state), so its file also names that run.
nlohmann::json timing_record(const Group& group, const RecordingInfo& recording,
                             const Combination& timed, std::size_t frames,
                             const LatencyStats& latency, const std::string& code,
                             const nlohmann::json& conditions);

}  // namespace uavtrack::engine
