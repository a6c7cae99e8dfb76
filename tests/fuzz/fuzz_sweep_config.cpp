// `sweep --config` (spec_from_json, then validate). Malformed JSON is the caller's parse error;
// a well-formed document with wrong keys, types or values must be a UsageError.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "uavtrack/engine/spec.hpp"

UAVTRACK_FUZZ_TARGET(sweep_config) {
  using namespace uavtrack;
  const nlohmann::json j = nlohmann::json::parse(fuzz::as_text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return fuzz::guarded([&] {
    engine::SweepSpec spec = engine::spec_from_json(j, "fuzz/sweep.json");
    if (spec.recordings.empty()) spec.recordings = {"rec"};
    engine::validate(spec);
  });
}
