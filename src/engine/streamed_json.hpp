#pragma once
// Compact JSON (nlohmann's dump(-1), byte for byte) of an object whose long members are
// streamed: a record's per-frame arrays are as long as its recording, so they are written value
// by value instead of being built as a JSON tree (~16 bytes per value) and a text first.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace uavtrack::engine {

using JsonWriter = std::function<void(std::ostream&)>;

/// `object`'s members and the streamed ones (keys not in `object`), in nlohmann's key order,
/// as object.dump() would write them all.
void write_object(std::ostream& out, const nlohmann::json& object,
                  std::vector<std::pair<std::string, JsonWriter>> streamed);

/// An array of `n` values, value(k) each.
void write_array(std::ostream& out, std::size_t n,
                 const std::function<nlohmann::json(std::size_t)>& value);

}  // namespace uavtrack::engine
