// reports/perf/latest.md: what the newest run measured and how it compares.
#include "uavtrack/perf/markdown.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace uavtrack::perf {
namespace {

std::string printf_string(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string format_duration(double ns) {
  if (!std::isfinite(ns)) return "–";
  const char* unit = "ns";
  double v = ns;
  if (ns >= 1e9)
    v = ns / 1e9, unit = "s";
  else if (ns >= 1e6)
    v = ns / 1e6, unit = "ms";
  else if (ns >= 1e3)
    v = ns / 1e3, unit = "µs";
  return printf_string(v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2f", v) + " " + unit;
}

std::string format_count(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return out;
}

std::string format_ratio(double r) {
  return std::isfinite(r) ? printf_string("%.3f", r) : "∞";
}

std::string short_commit(const Record& r) {
  std::string out = r.commit.substr(0, 10);
  if (r.dirty) out += "+dirty";
  return out;
}

std::string describe(const std::vector<Record>& history, std::size_t k) {
  std::ostringstream out;
  out << "#" << k << " `" << short_commit(history[k]) << "` (" << history[k].date << ")";
  return out.str();
}

std::string status(bool regression, bool improvement) {
  return regression ? "**REGRESSION**" : improvement ? "faster" : "";
}

void write_comparison(std::ostream& out, const std::vector<Record>& history, const Comparison& c) {
  out << "## Against the " << c.label << " run: " << describe(history, c.old_index) << "\n\n";
  if (!c.same_clock)
    out << "The runs measured different clocks (" << history[c.old_index].clock << " vs "
        << history[c.new_index].clock << " time): times are not compared.\n\n";
  else if (c.normalised)
    out << "Reference kernel (" << history[c.new_index].reference
        << "): " << format_ratio(c.reference_ratio)
        << " × the old run's time; the normalised ratios divide it out.\n\n";
  else
    out << "No reference kernel in both runs: times are compared raw.\n\n";
  std::size_t regressions = 0;
  for (const Delta& d : c.deltas) regressions += d.regression() ? 1 : 0;
  if (regressions)
    out << "**" << regressions << " regression(s).**\n\n";
  else
    out << "No regression.\n\n";

  bool header = false;
  for (const Delta& d : c.deltas) {
    if (!d.time) continue;
    if (!header) {
      out << "| Benchmark | Old median | New median | Ratio | Normalised | p (U test) | Reps | |\n"
             "|---|---:|---:|---:|---:|---:|---:|---|\n";
      header = true;
    }
    const TimeDelta& t = *d.time;
    const bool optimal = std::min(t.old_repetitions, t.new_repetitions) >= kUTestOptimalRepetitions;
    out << "| " << d.name << " | " << format_duration(t.old_median_ns) << " | "
        << format_duration(t.new_median_ns) << " | " << format_ratio(t.ratio) << " | "
        << format_ratio(t.normalised_ratio) << " | "
        << (t.p_value ? printf_string("%.4f", *t.p_value) + (optimal ? "" : " (few reps)") : "–")
        << " | " << t.old_repetitions << " vs " << t.new_repetitions << " | "
        << status(t.regression, t.improvement) << " |\n";
  }
  if (header) out << "\n";
  header = false;
  for (const Delta& d : c.deltas) {
    if (!d.instructions) continue;
    if (!header) {
      out << "| Replay (callgrind) | Old instructions | New instructions | Ratio | |\n"
             "|---|---:|---:|---:|---|\n";
      header = true;
    }
    const InstructionDelta& i = *d.instructions;
    out << "| " << d.name << " | " << format_count(i.old_count) << " | "
        << format_count(i.new_count) << " | " << format_ratio(i.ratio) << " | "
        << status(i.regression, i.improvement) << " |\n";
  }
  if (header) out << "\n";
  const auto list = [&out](const char* what, const std::vector<std::string>& names) {
    if (names.empty()) return;
    out << what;
    for (std::size_t k = 0; k < names.size(); ++k)
      out << (k ? ", " : " ") << "`" << names[k] << "`";
    out << "\n\n";
  };
  list("Only in the new run:", c.added);
  list("Only in the old run:", c.removed);
  list("Not compared, timed on other data (see each record's `data`):", c.other_data);
}

}  // namespace

std::string format_markdown(const std::vector<Record>& history,
                            const std::vector<Comparison>& comparisons,
                            const Thresholds& thresholds) {
  std::ostringstream out;
  if (history.empty()) return "# Performance\n\nThe history is empty.\n";
  const Record& now = history.back();
  out << "# Performance of `" << short_commit(now) << "`"
      << (now.subject.empty() ? "" : " — " + now.subject) << "\n\n";
  out << "Run " << now.date;
  const auto& machine = now.machine;
  if (machine.contains("cpu")) out << " on " << machine["cpu"].get<std::string>();
  if (machine.contains("cpus")) out << ", " << machine["cpus"].dump() << " cores";
  out << "; record #" << history.size() - 1 << " of reports/perf/history.jsonl.\n\n";
  out << "Flagged: instructions more than +" << printf_string("%g", thresholds.instructions * 100)
      << " %, or a slowdown of the normalised median by more than "
      << printf_string("%g", thresholds.time * 100)
      << " % that the Mann-Whitney U test finds significant (two-sided p < "
      << printf_string("%g", thresholds.alpha) << ", as Google Benchmark's compare.py).\n\n";
  if (comparisons.empty()) out << "No earlier run to compare with.\n\n";
  for (const Comparison& c : comparisons) write_comparison(out, history, c);

  out << "## This run\n\n| Benchmark | Median | MAD | Reps |\n|---|---:|---:|---:|\n";
  for (const auto& [name, stat] : now.times)
    out << "| " << name << " | " << format_duration(stat.median_ns) << " | "
        << format_duration(stat.mad_ns) << " | " << stat.samples_ns.size() << " |\n";
  if (!now.instructions.empty()) {
    out << "\n| Replay (callgrind) | Instructions |\n|---|---:|\n";
    for (const auto& [name, count] : now.instructions)
      out << "| " << name << " | " << format_count(count) << " |\n";
  }
  return out.str();
}

}  // namespace uavtrack::perf
