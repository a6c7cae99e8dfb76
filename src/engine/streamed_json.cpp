#include "streamed_json.hpp"

#include <algorithm>
#include <ostream>

namespace uavtrack::engine {

void write_object(std::ostream& out, const nlohmann::json& object,
                  std::vector<std::pair<std::string, JsonWriter>> streamed) {
  // nlohmann keeps an object's keys in a std::map (std::less): merge in that order.
  std::sort(streamed.begin(), streamed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  auto next = streamed.begin();
  const char* separator = "";
  const auto key = [&](const std::string& name) {
    out << separator << nlohmann::json(name).dump() << ':';
    separator = ",";
  };
  const auto stream_until = [&](const std::string* before) {
    for (; next != streamed.end() && (!before || next->first < *before); ++next) {
      key(next->first);
      next->second(out);
    }
  };
  out << '{';
  for (auto it = object.begin(); it != object.end(); ++it) {
    stream_until(&it.key());
    key(it.key());
    out << it.value().dump();
  }
  stream_until(nullptr);
  out << '}';
}

void write_array(std::ostream& out, std::size_t n,
                 const std::function<nlohmann::json(std::size_t)>& value) {
  out << '[';
  for (std::size_t k = 0; k < n; ++k) out << (k > 0 ? "," : "") << value(k).dump();
  out << ']';
}

}  // namespace uavtrack::engine
