#include "results_files.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "paper_boxes.hpp"
#include "several_targets.hpp"
#include "uavtrack/eval/result_fields.hpp"
#include "uavtrack/io/atomic_file.hpp"

namespace uavtrack::report {
namespace fs = std::filesystem;

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "—";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

namespace {

// One value of a run's row, written to both files unless said otherwise.
struct Cell {
  std::string name;
  nlohmann::json value;
  bool in_csv = true, in_json = true;
};

// The cells of a result struct's fields that name a column, in field-list order; the late ones
// go to `late`.
class Columns {
 public:
  Columns(std::vector<Cell>& cells, std::vector<Cell>& late) : cells_(cells), late_(late) {}

  template <class T, class... Rules>
  void operator()(const char*, const T& value, const Rules&... rules) {
    if constexpr (json_io::detail::HasFields<const T>) {
      fields(*this, value);
    } else {
      (add(value, rules), ...);
    }
  }

 private:
  template <class T, class Rule>
  void add(const T& value, const Rule& rule) {
    if constexpr (std::is_same_v<Rule, results::Column>)
      (rule.late ? late_ : cells_).push_back({rule.name, json_io::Writer::to_value(value)});
  }

  std::vector<Cell>& cells_;
  std::vector<Cell>& late_;
};

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_text(const nlohmann::json& value) {
  if (value.is_string()) return csv_field(value.get<std::string>());
  if (value.is_number_float()) return fixed(value.get<double>(), 9);
  return value.dump();
}

std::string recording_name(const SweepData& data, const std::string& id) {
  for (const RecordingData& rec : data.recordings)
    if (rec.id == id) return rec.name;
  return id;
}

// The row of a run: its identity, its figures (the field lists' columns), the latency of its
// timing (results.csv: the total's percentiles or nothing; results.json: an object if timed),
// its frame counts and hash, then the late columns. results.json alone says whether the run's
// median APE lies in the paper's box for its cell (null without one): a CSV column would be one
// more for scripts that index the columns by position.
std::vector<Cell> row(const SweepData& data, const RunData& r) {
  std::vector<Cell> cells{{"recording", recording_name(data, r.recording)},
                          {"recording_id", r.recording, false},
                          {"filter", r.tracker_filter().label()},
                          {"scans", json_io::write(r.scans_per_frame)},
                          {"mode", r.mode},
                          {"backend", r.backend},
                          {"radius_m", r.radius_m}};
  std::vector<Cell> late;
  Columns columns(cells, late);
  fields(columns, r.ape);
  fields(columns, r.quality);
  const TimingData* t = data.timing_of(r);
  const Percentiles& total = t ? t->latency.total : Percentiles{};
  for (const auto& [name, seconds] :
       {std::pair{"latency_p50_ms", total.p50}, std::pair{"latency_p95_ms", total.p95},
        std::pair{"latency_p99_ms", total.p99}})
    cells.push_back({name, t ? nlohmann::json(seconds * 1e3) : nlohmann::json(""), true, false});
  if (t)
    cells.push_back({"latency_ms",
                     {{"p50", total.p50 * 1e3},
                      {"p95", total.p95 * 1e3},
                      {"p99", total.p99 * 1e3},
                      {"frames_timed", t->frames}},
                     false});
  cells.insert(cells.end(), {{"frames", r.frames},
                             {"frames_computed_by_backend", r.frames_computed},
                             {"frames_compared_with_brute", r.frames_compared},
                             {"hash", r.hash}});
  const PaperBox* box = paper_box(r.filter, r.scans_per_frame.n(), r.mode);
  cells.push_back({"median_inside_paper_box",
                   box ? nlohmann::json(inside_box(*box, r.ape.median)) : nlohmann::json(), false});
  cells.insert(cells.end(), late.begin(), late.end());
  return cells;
}

void csv_line(std::ostringstream& csv, const std::vector<Cell>& cells, bool header) {
  bool first = true;
  for (const Cell& c : cells) {
    if (!c.in_csv) continue;
    csv << (first ? "" : ",") << (header ? c.name : csv_text(c.value));
    first = false;
  }
  csv << "\n";
}

}  // namespace

void results_files(const SweepData& data, const fs::path& dir, const nlohmann::json& dataset) {
  std::ostringstream csv;
  csv_line(csv, row(data, RunData{}), true);
  nlohmann::json rows = nlohmann::json::array();
  for (const RunData& r : data.runs) {
    const std::vector<Cell> cells = row(data, r);
    csv_line(csv, cells, false);
    nlohmann::json json_row = nlohmann::json::object();
    for (const Cell& c : cells)
      if (c.in_json) json_row[c.name] = c.value;
    rows.push_back(std::move(json_row));
  }
  write_text_atomically(dir / "results.csv", csv.str());
  nlohmann::json scans_axis = nlohmann::json::array();
  for (const ScanCount n : data.scans_per_frame) scans_axis.push_back(json_io::write(n));
  nlohmann::json results = {{"sweep",
                                   {{"filters", data.filter_labels()},
                                    {"scans", scans_axis},
                                    {"modes", data.modes},
                                    {"backends", data.backends},
                                    {"radii", data.radii},
                                    {"missing_runs", data.missing}}},
                                  {"machine", data.info},
                                  {"paper_box_ape_m", paper_boxes_json()},
                                  {"dataset", dataset},
                                  {"runs", rows}};
  // Only when an all-targets sweep ran, so every other results.json keeps its bytes.
  if (!data.all_targets_runs.empty()) results["all_targets_runs"] = several_targets_json(data);
  write_text_atomically(dir / "results.json", results.dump(1) + "\n");
}

}  // namespace uavtrack::report
