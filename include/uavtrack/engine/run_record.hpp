#pragma once
// The JSON of one finished combination (runs/<hash>.json) and of a recording
// (recordings/<id>.json). Per-frame arrays are rounded (1 us, 10 um) to keep files small; the
// summary statistics keep full precision. No wall times: they would break byte-identity.
#include <nlohmann/json.hpp>
#include <vector>

#include "uavtrack/engine/sweep.hpp"
#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::engine {

nlohmann::json run_record(const Combination& combination, const RecordingInfo& recording,
                          const std::vector<FrameResult>& frames, const RunEvaluation& evaluation);

nlohmann::json recording_record(const RecordingInfo& info, const Recording& recording);

/// The timing file of a group: latency percentiles of the timing pass.
nlohmann::json timing_record(const Group& group, const RecordingInfo& recording,
                             const TrackerConfig& config, std::size_t frames,
                             const LatencyStats& latency);

}  // namespace uavtrack::engine
