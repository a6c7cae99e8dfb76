#pragma once
// Per-commit performance tracking (`make perf`, docs/perf.md). One run of the suite becomes a
// Record: the per-repetition times of every Google Benchmark it ran (median, MAD and the samples
// themselves, so a later run can be U-tested against it) and the callgrind instruction counts of
// the fixed replays. Records are appended, one JSON object per line, to a history that travels
// with the repository; the latest one is compared with its predecessor and with a baseline.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavtrack/perf/stats.hpp"

namespace uavtrack::perf {

struct Record {
  std::string commit;                                 // full hash
  bool dirty = false;                                 // the work tree had uncommitted changes
  std::string subject;                                // first line of the commit message
  std::string date;                                   // UTC, ISO 8601
  nlohmann::json machine = nlohmann::json::object();  // host, cpu, cores, MHz, kernel, build...
  std::string reference;                  // the benchmark that normalises time ("" when none ran)
  std::string clock = "cpu";              // "cpu" (cpu_time: the thread's own CPU time) or "real"
  std::map<std::string, TimeStat> times;  // Google Benchmark name -> time
  // Google Benchmark name -> the data it ran on (its label, e.g. the recording id of the windows
  // searched); times are compared only between runs on the same data.
  std::map<std::string, std::string> data;
  std::map<std::string, std::uint64_t> instructions;  // replay name -> instructions (Ir)
};

inline constexpr int kHistorySchema = 1;
inline constexpr const char* kReferenceKernel = "Perf/ReferenceKernel";

nlohmann::json to_json(const Record& record);
/// `source` and `line` name the place in errors (InputError).
Record record_from_json(const nlohmann::json& j, const std::filesystem::path& source, int line);

/// All records of a history file, oldest first; a missing file is an empty history.
std::vector<Record> read_history(const std::filesystem::path& path);
/// Appends one line (the whole file is rewritten atomically, so a crash never truncates it).
void append_history(const std::filesystem::path& path, const Record& record);

/// A record's times from a Google Benchmark JSON report (--benchmark_format=json): iterations
/// only (aggregates are recomputed from them), record.clock's time, converted to ns; a
/// benchmark's "label" becomes its record.data. The "context" becomes the machine summary's
/// "benchmark" part.
void read_benchmark_json(const std::filesystem::path& path, Record& record);

/// The total of the first event (Ir) in a callgrind output file.
std::uint64_t read_callgrind_total(const std::filesystem::path& path);

/// Finds a record by index (0 = oldest, negative from the newest: -1 is the newest) or by commit
/// prefix (at least 4 hex digits; the newest such record). UsageError when none matches.
std::size_t find_record(const std::vector<Record>& history, const std::string& ref);

}  // namespace uavtrack::perf
