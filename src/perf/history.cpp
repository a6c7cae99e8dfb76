// The performance history (one JSON record per line) and the two inputs a record is made of:
// Google Benchmark's JSON report and callgrind's output files.
#include "uavtrack/perf/history.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string_view>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/json_reader.hpp"

namespace uavtrack::perf {
namespace {

using nlohmann::json;

// The history has one record a line: its errors name the line.
json parse_line(const std::string& text, const std::filesystem::path& source, int line) {
  try {
    return json_io::parse(text, source);
  } catch (const InputError&) {
    throw InputError(source, at_line(static_cast<std::uint64_t>(line)), "not valid JSON");
  }
}

double to_ns(double value, const std::string& unit, const std::filesystem::path& source,
             const std::string& name) {
  if (unit == "ns") return value;
  if (unit == "us") return value * 1e3;
  if (unit == "ms") return value * 1e6;
  if (unit == "s") return value * 1e9;
  throw InputError(source, "benchmark " + name, "unknown time_unit '" + unit + "'");
}

}  // namespace

json to_json(const Record& record) {
  json times = json::object();
  for (const auto& [name, stat] : record.times)
    times[name] = {
        {"median_ns", stat.median_ns}, {"mad_ns", stat.mad_ns}, {"samples_ns", stat.samples_ns}};
  json instructions = json::object();
  for (const auto& [name, count] : record.instructions) instructions[name] = count;
  json data = json::object();
  for (const auto& [name, what] : record.data) data[name] = what;
  return {{"schema", kHistorySchema},
          {"commit", record.commit},
          {"dirty", record.dirty},
          {"subject", record.subject},
          {"date", record.date},
          {"machine", record.machine},
          {"reference", record.reference},
          {"clock", record.clock},
          {"times", times},
          {"data", data},
          {"instructions", instructions}};
}

Record record_from_json(const json& j, const std::filesystem::path& source, int line) {
  const std::string where = at_line(static_cast<std::uint64_t>(line));
  try {
    if (!j.is_object()) throw InputError(source, where, "a record must be a JSON object");
    // nlohmann's get<> of a fraction or an out-of-range number into an integer is undefined.
    if (!j.at("schema").is_number_integer())
      throw InputError(source, where,
                       "schema: expected an integer, found " + j.at("schema").dump());
    const int schema = j.at("schema").get<int>();
    if (schema != kHistorySchema)
      throw InputError(source, where,
                       "record schema " + std::to_string(schema) + " (this build reads " +
                           std::to_string(kHistorySchema) + ")");
    Record record;
    record.commit = j.at("commit").get<std::string>();
    record.dirty = j.value("dirty", false);
    record.subject = j.value("subject", "");
    record.date = j.at("date").get<std::string>();
    record.machine = j.value("machine", json::object());
    record.reference = j.value("reference", "");
    record.clock = j.value("clock", "cpu");
    for (const auto& [name, t] : j.at("times").items()) {
      TimeStat stat;
      stat.median_ns = t.at("median_ns").get<double>();
      stat.mad_ns = t.at("mad_ns").get<double>();
      stat.samples_ns = t.value("samples_ns", std::vector<double>{});
      record.times.emplace(name, std::move(stat));
    }
    // Records before the data were kept have none: their times match no labelled run.
    const json data = j.value("data", json::object());  // kept alive: items() only refers to it
    for (const auto& [name, what] : data.items())
      record.data.emplace(name, what.get<std::string>());
    for (const auto& [name, count] : j.at("instructions").items()) {
      if (!count.is_number_unsigned())
        throw InputError(
            source, where,
            "instructions." + name + ": expected a non-negative integer, found " + count.dump());
      record.instructions.emplace(name, count.get<std::uint64_t>());
    }
    return record;
  } catch (const json::exception& e) {
    throw InputError(source, where, std::string("bad record: ") + e.what());
  }
}

std::vector<Record> read_history(const std::filesystem::path& path) {
  std::vector<Record> history;
  if (!std::filesystem::exists(path)) return history;
  std::istringstream text(read_text(path));
  std::string line;
  for (int number = 1; std::getline(text, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    history.push_back(record_from_json(parse_line(line, path, number), path, number));
  }
  return history;
}

void append_history(const std::filesystem::path& path, const Record& record) {
  std::string text = std::filesystem::exists(path) ? read_text(path) : std::string();
  if (!text.empty() && text.back() != '\n') text += '\n';
  text += to_json(record).dump() + '\n';
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_text_atomically(path, text);
}

namespace {

/// Google Benchmark writes a counter that is not a number as a bare NaN or Infinity (e.g. the
/// coefficient of variation of a counter whose mean is 0), which is not JSON: those tokens,
/// outside strings, become null. Byte offsets of later errors shift by at most a few bytes.
std::string with_null_for_non_finite(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size())
        out += text[++i];
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    const std::size_t at = c == '-' ? i + 1 : i;
    bool replaced = false;
    for (const std::string_view token : {"NaN", "Infinity"})
      if (text.compare(at, token.size(), token) == 0) {
        out += "null";
        i = at + token.size() - 1;
        replaced = true;
        break;
      }
    if (!replaced) out += c;
  }
  return out;
}

void read_benchmark_report(const json& j, const std::filesystem::path& path, Record& record) {
  if (!j.contains("benchmarks") || !j["benchmarks"].is_array())
    throw InputError(path, "top level", "no \"benchmarks\" array (not a Google Benchmark report)");
  if (record.clock != "cpu" && record.clock != "real")
    throw UsageError("clock must be cpu or real, not '" + record.clock + "'");
  const std::string field = record.clock + "_time";
  std::map<std::string, std::vector<double>> samples;
  for (const json& b : j["benchmarks"]) {
    if (b.value("run_type", "iteration") != "iteration" || b.value("error_occurred", false))
      continue;
    const std::string name = b.value("run_name", b.value("name", ""));
    if (!b.contains(field) || !b[field].is_number())
      throw InputError(path, "benchmark " + name, "no " + field);
    samples[name].push_back(to_ns(b[field].get<double>(), b.value("time_unit", "ns"), path, name));
    if (b.contains("label") && !b["label"].get<std::string>().empty())
      record.data[name] = b["label"].get<std::string>();
  }
  for (auto& [name, values] : samples) record.times[name] = time_stat(std::move(values));
  if (record.times.count(kReferenceKernel)) record.reference = kReferenceKernel;
  if (j.contains("context")) {
    const json& c = j["context"];
    json summary = json::object();
    for (const char* key :
         {"host_name", "num_cpus", "mhz_per_cpu", "cpu_scaling_enabled", "library_build_type"})
      if (c.contains(key)) summary[key] = c[key];
    if (c.contains("caches"))
      for (const json& cache : c["caches"])
        summary["caches"].push_back("L" + std::to_string(cache.value("level", 0)) + " " +
                                    cache.value("type", "") + " " +
                                    std::to_string(cache.value("size", 0) / 1024) + " KiB");
    record.machine["benchmark"] = summary;
  }
}

}  // namespace

void read_benchmark_json(const std::filesystem::path& path, Record& record) {
  const json j = json_io::parse(with_null_for_non_finite(read_text(path)), path);
  // A benchmark or cache entry of the wrong JSON type makes nlohmann throw: still bad input.
  try {
    read_benchmark_report(j, path, record);
  } catch (const json::exception& e) {
    throw InputError(path, "benchmarks", std::string("bad report: ") + e.what());
  }
}

std::uint64_t read_callgrind_total(const std::filesystem::path& path) {
  std::istringstream text(read_text(path));
  std::string line;
  std::optional<std::uint64_t> summary;
  for (int number = 1; std::getline(text, line); ++number) {
    for (const char* key : {"totals:", "summary:"}) {
      if (line.rfind(key, 0) != 0) continue;
      std::istringstream fields(line.substr(std::string(key).size()));
      std::uint64_t first = 0;
      if (!(fields >> first))
        throw InputError(path, at_line(static_cast<std::uint64_t>(number)), "no event count");
      if (std::string(key) == "totals:") return first;
      summary = first;
    }
  }
  if (!summary) throw InputError(path, "end of file", "no totals: line (not a callgrind output)");
  return *summary;
}

std::size_t find_record(const std::vector<Record>& history, const std::string& ref) {
  // Up to 3 digits is an index; a commit prefix has at least 4.
  const std::string digits = !ref.empty() && ref[0] == '-' ? ref.substr(1) : ref;
  const bool is_index =
      !digits.empty() && digits.size() <= 3 &&
      std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); });
  if (is_index) {
    const long index = std::stol(ref);
    const long size = static_cast<long>(history.size());
    const long position = index < 0 ? size + index : index;
    if (position < 0 || position >= size)
      throw UsageError("baseline index " + ref + " is outside the history (" +
                       std::to_string(size) + " records)");
    return static_cast<std::size_t>(position);
  }
  if (ref.size() < 4 ||
      !std::all_of(ref.begin(), ref.end(), [](unsigned char c) { return std::isxdigit(c); }))
    throw UsageError("baseline '" + ref +
                     "' is neither a record index nor a commit prefix of 4+ hex digits");
  for (std::size_t k = history.size(); k-- > 0;)
    if (history[k].commit.rfind(ref, 0) == 0) return k;
  throw UsageError("no record of commit " + ref + " in the history");
}

}  // namespace uavtrack::perf
