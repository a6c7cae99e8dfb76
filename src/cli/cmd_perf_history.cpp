// `uavtrack perf record|compare`: the performance history (docs/perf.md).
//   perf record   Google Benchmark JSON + callgrind outputs -> one record appended to the history
//   perf compare  the newest record against the previous one and a baseline -> latest.md/.png
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/machine.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/perf/markdown.hpp"
#include "uavtrack/perf/trend.hpp"

namespace uavtrack::cli {
namespace {

constexpr int kExitRegression = 3;

struct RecordOptions {
  std::string benchmarks;                 // Google Benchmark JSON
  std::vector<std::string> instructions;  // NAME=CALLGRIND_OUT
  std::string history;
  std::string commit = "unknown";
  std::string subject;
  bool dirty = false;
  std::string valgrind;
  std::string clock = "cpu";
};

// The history's machine keys (cpu, cpus, compiler, host, kernel), kept as they were recorded.
nlohmann::json machine_summary() {
  const engine::Machine machine = engine::this_machine();
  nlohmann::json m = {{"cpu", machine.cpu}, {"cpus", machine.cpus}, {"compiler", machine.compiler}};
  if (!machine.host.empty()) {
    m["host"] = machine.host;
    m["kernel"] = machine.kernel;
  }
  return m;
}

int run_record(const RecordOptions& o) {
  perf::Record record;
  record.commit = o.commit;
  record.subject = o.subject;
  record.dirty = o.dirty;
  record.clock = o.clock;
  record.date = engine::utc_now();
  record.machine = machine_summary();
  if (!o.valgrind.empty()) record.machine["valgrind"] = o.valgrind;
  if (!o.benchmarks.empty()) perf::read_benchmark_json(o.benchmarks, record);
  for (const std::string& spec : o.instructions) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw UsageError("--instructions wants NAME=CALLGRIND_OUT, got '" + spec + "'");
    record.instructions[spec.substr(0, eq)] = perf::read_callgrind_total(spec.substr(eq + 1));
  }
  if (record.times.empty() && record.instructions.empty())
    throw UsageError("nothing to record: no benchmark times and no instruction counts");
  perf::append_history(o.history, record);
  std::cout << o.history << ": record #" << perf::read_history(o.history).size() - 1 << " ("
            << record.times.size() << " benchmarks, " << record.instructions.size()
            << " instruction counts)\n";
  return 0;
}

struct CompareOptions {
  std::string history;
  std::string baseline;
  std::string out_dir;
  bool fail_on_regression = false;
  std::size_t last = 30;
  perf::Thresholds thresholds;
};

void print_summary(const std::vector<perf::Record>& history, const perf::Comparison& c) {
  std::size_t regressions = 0;
  for (const perf::Delta& d : c.deltas) regressions += d.regression() ? 1 : 0;
  std::cout << "against the " << c.label << " run #" << c.old_index << " ("
            << history[c.old_index].commit.substr(0, 10) << "): ";
  if (c.normalised)
    std::cout << "reference kernel x" << std::setprecision(3) << c.reference_ratio << ", ";
  if (regressions)
    std::cout << regressions << " regression(s)\n";
  else
    std::cout << "no regression\n";
  for (const perf::Delta& d : c.deltas) {
    if (d.time && d.time->regression)
      std::cout << "  REGRESSION time " << d.name << ": x" << std::setprecision(3)
                << d.time->normalised_ratio << " (normalised), p = " << std::setprecision(2)
                << *d.time->p_value << "\n";
    if (d.instructions && d.instructions->regression)
      std::cout << "  REGRESSION instructions " << d.name << ": " << d.instructions->old_count
                << " -> " << d.instructions->new_count << " (x" << std::setprecision(4)
                << d.instructions->ratio << ")\n";
  }
}

int run_compare(const CompareOptions& o) {
  const std::vector<perf::Record> history = perf::read_history(o.history);
  if (history.empty()) throw UsageError(o.history + ": the history is empty (run perf record)");
  const std::size_t newest = history.size() - 1;

  std::vector<perf::Comparison> comparisons;
  const auto add = [&](std::size_t old_index, const char* label) {
    perf::Comparison c = perf::compare(history[old_index], history[newest], o.thresholds);
    c.label = label;
    c.old_index = old_index;
    c.new_index = newest;
    comparisons.push_back(std::move(c));
  };
  if (newest > 0) add(newest - 1, "previous");
  if (!o.baseline.empty()) {
    const std::size_t base = perf::find_record(history, o.baseline);
    if (base == newest) throw UsageError("baseline " + o.baseline + " is the newest record itself");
    if (base != newest - 1) add(base, "baseline");
  }

  const std::filesystem::path out(o.out_dir);
  std::filesystem::create_directories(out);
  write_text_atomically(out / "latest.md",
                        perf::format_markdown(history, comparisons, o.thresholds));
  perf::TrendOptions trend;
  trend.last = o.last;
  perf::write_trend_png(out / "latest.png", history, trend);

  std::cout << "perf: record #" << newest << " (" << history[newest].commit.substr(0, 10) << ")\n";
  bool regression = false;
  for (const perf::Comparison& c : comparisons) {
    print_summary(history, c);
    regression = regression || c.regression();
  }
  std::cout << "wrote " << (out / "latest.md").string() << " and " << (out / "latest.png").string()
            << "\n";
  return regression && o.fail_on_regression ? kExitRegression : 0;
}

CommandRegistration register_perf_history{
    "perf-history", [](CLI::App& app) {
      CLI::App* perf =
          group(app, "perf", "Per-commit performance tracking (scripts/perf, make perf)");

      auto* record = perf->add_subcommand("record", "Append one run's measurements to the history");
      auto rec = std::make_shared<RecordOptions>();
      record->add_option("--benchmarks", rec->benchmarks, "Google Benchmark JSON report")
          ->check(CLI::ExistingFile);
      record->add_option("--instructions", rec->instructions,
                         "NAME=FILE: callgrind output of a replay (repeatable)");
      record->add_option("--history", rec->history, "History file (JSON lines)")->required();
      record->add_option("--commit", rec->commit, "Commit measured")->capture_default_str();
      record->add_option("--subject", rec->subject, "Its subject line");
      record->add_flag("--dirty", rec->dirty, "The work tree had uncommitted changes");
      record->add_option("--clock", rec->clock, "Time recorded: cpu (cpu_time) or real (real_time)")
          ->check(CLI::IsMember({"cpu", "real"}))
          ->capture_default_str();
      record->add_option("--valgrind", rec->valgrind,
                         "valgrind --version, for the machine summary");
      on_run(record, [rec] { return run_record(*rec); });

      auto* cmp = perf->add_subcommand(
          "compare", "Compare the newest record with the previous one (and a baseline)");
      auto c = std::make_shared<CompareOptions>();
      cmp->add_option("--history", c->history, "History file (JSON lines)")->required();
      cmp->add_option("--baseline", c->baseline,
                      "Record index (0 oldest, -1 newest) or commit prefix (4+ hex digits)");
      cmp->add_option("-o,--out-dir", c->out_dir, "Where latest.md and latest.png go")->required();
      cmp->add_flag("--fail-on-regression", c->fail_on_regression,
                    "Exit 3 when anything is flagged");
      cmp->add_option("--last", c->last, "Runs shown in the PNG")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      cmp->add_option("--instructions-threshold", c->thresholds.instructions,
                      "Flag instruction counts above 1 + this")
          ->capture_default_str();
      cmp->add_option("--time-threshold", c->thresholds.time,
                      "Flag significant normalised slowdowns above 1 + this")
          ->capture_default_str();
      cmp->add_option("--alpha", c->thresholds.alpha, "U test significance level")
          ->capture_default_str();
      on_run(cmp, [c] { return run_compare(*c); });
    }};

}  // namespace
}  // namespace uavtrack::cli
