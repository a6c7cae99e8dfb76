#pragma once
// Per-commit performance tracking (`make perf`, docs/perf.md). One run of the suite becomes a
// Record: the per-repetition times of every Google Benchmark it ran (median, MAD and the samples
// themselves, so a later run can be U-tested against it) and the callgrind instruction counts of
// the fixed replays. Records are appended, one JSON object per line, to a history that travels
// with the repository; the latest one is compared with its predecessor and with a baseline.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace uavtrack::perf {

// ---------------------------------------------------------------------------------------------
// Statistics

double median(std::vector<double> values);  // NaN when empty
/// Median absolute deviation from the median (unscaled: no 1.4826 factor).
double median_absolute_deviation(const std::vector<double>& values);

/// Google Benchmark's tools/compare.py: no U test under 2 repetitions a side, and results are
/// "unreliable" under 9.
inline constexpr std::size_t kUTestMinRepetitions = 2;
inline constexpr std::size_t kUTestOptimalRepetitions = 9;

struct UTest {
  double u = 0;        // U of the first sample (pairs where it is the larger, ties count half)
  double p_value = 1;  // two-sided
  bool exact = false;  // exact null distribution (else normal approximation)
};

/// Two-sided Mann-Whitney U test as scipy.stats.mannwhitneyu(a, b, alternative='two-sided')
/// (scipy >= 1.7, method 'auto', which compare.py calls): exact when one sample has at most 8
/// values and there are no ties, otherwise the normal approximation with tie and continuity
/// corrections. Empty samples give nullopt.
std::optional<UTest> mann_whitney_u(std::span<const double> a, std::span<const double> b);

// ---------------------------------------------------------------------------------------------
// Records and the history

struct TimeStat {
  double median_ns = 0;
  double mad_ns = 0;
  std::vector<double> samples_ns;  // one per repetition, rounded to kSampleDigits digits
};
inline constexpr int kSampleDigits = 5;

/// Builds a TimeStat from raw per-repetition times.
TimeStat time_stat(std::vector<double> samples_ns);

struct Record {
  std::string commit;                                 // full hash
  bool dirty = false;                                 // the work tree had uncommitted changes
  std::string subject;                                // first line of the commit message
  std::string date;                                   // UTC, ISO 8601
  nlohmann::json machine = nlohmann::json::object();  // host, cpu, cores, MHz, kernel, build...
  std::string reference;                  // the benchmark that normalises time ("" when none ran)
  std::string clock = "cpu";              // "cpu" (cpu_time: the thread's own CPU time) or "real"
  std::map<std::string, TimeStat> times;  // Google Benchmark name -> time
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
/// only (aggregates are recomputed from them), record.clock's time, converted to ns. Its
/// "context" becomes the machine summary's "benchmark" part.
void read_benchmark_json(const std::filesystem::path& path, Record& record);

/// The total of the first event (Ir) in a callgrind output file.
std::uint64_t read_callgrind_total(const std::filesystem::path& path);

/// Finds a record by index (0 = oldest, negative from the newest: -1 is the newest) or by commit
/// prefix (at least 4 hex digits; the newest such record). UsageError when none matches.
std::size_t find_record(const std::vector<Record>& history, const std::string& ref);

// ---------------------------------------------------------------------------------------------
// Comparison

struct Thresholds {
  double instructions = 0.02;  // flag instruction counts more than 2 % above the old ones
  double time = 0.10;          // flag a significant (U test) slowdown of more than 10 %
  double alpha = 0.05;         // U test significance level (compare.py's default)
};

struct TimeDelta {
  double old_median_ns = 0, new_median_ns = 0;
  double ratio = 1;               // new / old medians
  double normalised_ratio = 1;    // the same, each divided by its run's reference kernel median
  std::optional<double> p_value;  // on the normalised samples; none under 2 repetitions a side
  std::size_t old_repetitions = 0, new_repetitions = 0;
  bool regression = false;
  bool improvement = false;  // significant and more than `time` faster
};

struct InstructionDelta {
  std::uint64_t old_count = 0, new_count = 0;
  double ratio = 1;
  bool regression = false;
  bool improvement = false;
};

struct Delta {
  std::string name;
  std::optional<TimeDelta> time;
  std::optional<InstructionDelta> instructions;
  bool regression() const {
    return (time && time->regression) || (instructions && instructions->regression);
  }
};

struct Comparison {
  std::string label;          // "previous" or "baseline"
  std::size_t old_index = 0;  // positions in the history
  std::size_t new_index = 0;
  bool normalised = false;     // both runs measured the reference kernel
  bool same_clock = true;      // else times are not compared at all
  double reference_ratio = 1;  // new / old reference kernel medians (the machine's speed)
  std::vector<Delta> deltas;   // benchmarks present in both runs, by name
  std::vector<std::string> added, removed;  // present in only the new / the old run
  bool regression() const;
};

Comparison compare(const Record& old_run, const Record& new_run, const Thresholds& thresholds = {});

// ---------------------------------------------------------------------------------------------
// Output

/// reports/perf/latest.md: the newest record and its comparisons as Markdown tables.
std::string format_markdown(const std::vector<Record>& history,
                            const std::vector<Comparison>& comparisons,
                            const Thresholds& thresholds);

struct TrendOptions {
  std::size_t last = 30;  // records shown (the newest)
  int panel_width = 420, panel_height = 230;
  int columns = 3;
};

/// The history as trend lines, one panel per benchmark and per instruction count, written as PNG.
void write_trend_png(const std::filesystem::path& path, const std::vector<Record>& history,
                     const TrendOptions& options = {});

}  // namespace uavtrack::perf
