// What `--all-targets` accepts, and the names of how its tracks end (multi_target.hpp).
#include <cmath>

#include "uavtrack/core/error.hpp"
#include "uavtrack/track/multi_target.hpp"

namespace uavtrack {

std::string to_string(TrackEnd end) {
  switch (end) {
    case TrackEnd::recording_end:
      return "recording_end";
    case TrackEnd::uncertain:
      return "uncertain";
    case TrackEnd::duplicate:
      return "duplicate";
    case TrackEnd::unconfirmed:
      return "unconfirmed";
  }
  return "?";
}

void validate(const TrackerConfig& config, const MultiTargetOptions& options) {
  validate(config);
  if (!config.background.enabled)
    throw UsageError(
        "--all-targets needs the background model (background.enabled, as the robust profile "
        "has): without it every target-sized patch of scene is a target");
  if (config.integration.adaptive || config.integration.dynamic)
    throw UsageError(
        "--all-targets: adaptive and dynamic integration choose their windows for one target; "
        "use a fixed N");
  if (options.confirm_hits < 1 || options.confirm_hits > options.confirm_frames)
    throw UsageError("--all-targets: confirm_hits must be within 1..confirm_frames");
  if (options.birth_points < 1) throw UsageError("--all-targets: birth_points must be >= 1");
  if (!(options.confirm_motion_m >= 0))
    throw UsageError("--all-targets: confirm_motion_m must be >= 0");
  for (const double v : {options.confirm_within_s, options.coast_s, options.delete_sigma_m,
                         options.target_radius_m, options.persist_s})
    if (!(v > 0) || !std::isfinite(v))
      throw UsageError("--all-targets: the lifecycle's times and sizes must be positive");
}

}  // namespace uavtrack
