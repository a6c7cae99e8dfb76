// TrackerConfig JSON (config_from_json). Malformed JSON is the caller's parse error; a
// well-formed document with wrong keys, types or values must be a UsageError.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "uavtrack/track/config.hpp"

UAVTRACK_FUZZ_TARGET(config) {
  using namespace uavtrack;
  const nlohmann::json j = nlohmann::json::parse(fuzz::as_text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return fuzz::guarded([&] {
    const TrackerConfig config = config_from_json(j);
    (void)config_from_json(to_json(config));  // what it reads, it writes back readably
  });
}
