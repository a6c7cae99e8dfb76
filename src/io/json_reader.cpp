#include "uavtrack/io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace uavtrack::json_io {
namespace {

std::string number_text(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

std::string found(const nlohmann::json& v) {
  return ", found " + std::string(v.type_name());
}

// Where the parser is, as a key path ("provenance.a[3].b"), to name a value nested too deep.
// nlohmann's parser does not recurse, but copying, dumping and comparing a tree do, once per
// level: a 10^6-deep provenance overflowed the stack of `uavtrack info`. So the depth is bounded
// while parsing, before any tree that deep exists.
class DepthGuard {
 public:
  explicit DepthGuard(const std::filesystem::path& source) : source_(source) {}

  bool operator()(int depth, nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        // `depth` counts the containers around this one.
        if (depth >= kMaxDepth)
          throw InputError(source_, where(),
                           "nested deeper than " + std::to_string(kMaxDepth) + " levels");
        levels_.push_back({event == Event::array_start, 0, {}});
        break;
      case Event::key:
        levels_.back().key = parsed.get<std::string>();
        break;
      case Event::object_end:
      case Event::array_end:
        levels_.pop_back();
        next_element();
        break;
      case Event::value:
        next_element();
        break;
    }
    return true;
  }

 private:
  struct Level {
    bool array;
    std::size_t index;
    std::string key;
  };

  void next_element() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
  }

  // At most ~100 characters: the first levels say where the deep value hangs.
  std::string where() const {
    constexpr std::size_t kShown = 96;
    std::string path;
    std::size_t shown = 0;
    for (; shown < levels_.size() && path.size() <= kShown; ++shown) {
      const Level& level = levels_[shown];
      if (level.array)
        path += "[" + std::to_string(level.index) + "]";
      else
        path += (path.empty() ? "" : ".") + level.key;
    }
    if (shown < levels_.size() || path.size() > kShown + 4)
      return path.substr(0, kShown + 4) + "...";
    return path.empty() ? "top level" : path;
  }

  const std::filesystem::path& source_;
  std::vector<Level> levels_;
};

}  // namespace

nlohmann::json parse(std::string_view text, const std::filesystem::path& source) {
  try {
    // DepthGuard costs ~6 % of the parse (5 MB of numbers: 52.5 -> 55.9 ms of CPU); a pre-scan
    // for the depth costs as much.
    return nlohmann::json::parse(text, DepthGuard(source));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, at_byte(e.byte), "not valid JSON");
  } catch (const nlohmann::json::out_of_range&) {
    // The parser gives no offset for a number too large for a double (1e999).
    throw InputError(source, "top level", "not valid JSON: a number out of range");
  }
}

nlohmann::json read_file(const std::filesystem::path& path) {
  return parse(read_text(path), path);
}

std::optional<std::string> first_non_finite(const nlohmann::json& j) {
  if (j.is_number_float()) {
    if (std::isfinite(j.get<double>())) return std::nullopt;
    return std::string();
  }
  if (!j.is_structured()) return std::nullopt;
  std::size_t index = 0;
  for (const auto& [key, value] : j.items()) {
    const std::string here = j.is_array() ? "[" + std::to_string(index++) + "]" : key;
    if (auto inner = first_non_finite(value)) {
      if (inner->empty()) return here;
      return here + (inner->front() == '[' ? "" : ".") + *inner;
    }
  }
  return std::nullopt;
}

std::vector<std::string> file_stems(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string Bound::rule() const {
  if (high == std::numeric_limits<double>::infinity()) {
    if (low_open) return low == 0 ? "must be positive" : "must be above " + number_text(low);
    return "must be at least " + number_text(low);
  }
  return "must be within " + std::string(low_open ? "(" : "[") + number_text(low) + ", " +
         number_text(high) + "]";
}

std::string detail::quoted_names(std::span<const std::string_view> names) {
  std::string out;
  for (const std::string_view name : names)
    out += (out.empty() ? "\"" : ", \"") + std::string(name) + "\"";
  return out;
}

Reader::Reader(const nlohmann::json& object, std::filesystem::path file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_.is_object())
    fail(path_.empty() ? "top level" : path_, "expected an object" + found(object_));
}

void Reader::finish() const {
  for (const auto& [key, value] : object_.items())
    if (std::find(seen_.begin(), seen_.end(), key) == seen_.end())
      fail(detail::qualified(path_, key), "unknown key");
}

void Reader::fail(const std::string& path, const std::string& what) const {
  throw InputError(file_, path, what);
}

void Reader::expect_array(const nlohmann::json& v, const std::string& path,
                          std::size_t size) const {
  if (!v.is_array()) fail(path, "expected an array" + found(v));
  if (size > 0 && v.size() != size)
    fail(path, "expected " + std::to_string(size) + " entries, found " + std::to_string(v.size()));
}

void Reader::read_value(const nlohmann::json& v, const std::string& path, bool& out) const {
  if (!v.is_boolean()) fail(path, "expected true or false" + found(v));
  out = v.get<bool>();
}

void Reader::read_value(const nlohmann::json& v, const std::string& path, int& out) const {
  if (!v.is_number_integer()) fail(path, "expected an integer" + found(v));
  const auto value = v.get<std::int64_t>();
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > std::numeric_limits<int>::max())
    fail(path, "out of range, found " + v.dump());
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    fail(path, "out of range, found " + v.dump());
  out = static_cast<int>(value);
}

void Reader::read_value(const nlohmann::json& v, const std::string& path,
                        std::uint64_t& out) const {
  if (!v.is_number_unsigned()) fail(path, "expected a non-negative integer" + found(v));
  out = v.get<std::uint64_t>();
}

void Reader::read_value(const nlohmann::json& v, const std::string& path, double& out) const {
  if (!v.is_number()) fail(path, "expected a number" + found(v));
  out = v.get<double>();
}

void Reader::read_value(const nlohmann::json& v, const std::string& path, std::string& out) const {
  if (!v.is_string()) fail(path, "expected a string" + found(v));
  out = v.get<std::string>();
}

void Reader::read_value(const nlohmann::json& v, const std::string& path,
                        nlohmann::json& out) const {
  if (!v.is_object()) fail(path, "expected an object" + found(v));
  out = v;
}

}  // namespace uavtrack::json_io
