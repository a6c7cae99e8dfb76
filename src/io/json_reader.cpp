#include "uavtrack/io/json_reader.hpp"

#include <algorithm>
#include <sstream>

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

}  // namespace

nlohmann::json parse(std::string_view text, const std::filesystem::path& source) {
  try {
    return nlohmann::json::parse(text);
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
