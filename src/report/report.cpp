#include "uavtrack/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "accuracy.hpp"
#include "claims.hpp"
#include "dataset.hpp"
#include "document.hpp"
#include "figures.hpp"
#include "results_files.hpp"
#include "several_targets.hpp"
#include "uavtrack/plot/plot.hpp"
#include "sweep_data.hpp"
#include "target_points.hpp"
#include "uavtrack/engine/machine.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack::report {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> approximate_backends(const SweepData& data) {
  std::vector<std::string> out;
  for (const std::string& b : data.backends) {
    // A backend this binary does not have (results from another build): not classified.
    const SearchBackendEntry* entry = find_search_backend(b);
    if (entry && !entry->exact) out.push_back(b);
  }
  return out;
}

double max_estimate_difference(const RunData& a, const RunData& b) {
  if (a.estimate.x.size() != b.estimate.x.size()) return INFINITY;
  double worst = 0;
  for (std::size_t k = 0; k < a.estimate.x.size(); ++k)
    worst = std::max({worst, std::abs(a.estimate.x[k] - b.estimate.x[k]),
                      std::abs(a.estimate.y[k] - b.estimate.y[k]),
                      std::abs(a.estimate.z[k] - b.estimate.z[k])});
  return worst;
}

void backend_tables(Document& doc, const SweepData& data, const RecordingData& rec,
                    const std::vector<std::string>& approximate) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& mode : data.modes)
    for (const std::string& b : data.backends)
      for (const ScanCount n : data.scans_per_frame)
        if (const TimingData* t = data.timing(rec.id, n, mode, b))
          rows.push_back({b, mode, n.label(), fixed(t->latency.total.p50 * 1e3, 3),
                          fixed(t->latency.total.p95 * 1e3, 3),
                          fixed(t->latency.total.p99 * 1e3, 3),
                          fixed(t->latency.integrate.p50 * 1e3, 3),
                          fixed(t->latency.search.p50 * 1e3, 4), std::to_string(t->frames)});
  if (!rows.empty())
    doc.table({"backend", "mode", "N", "total p50 [ms]", "total p95 [ms]", "total p99 [ms]",
               "window+build p50 [ms]", "search p50 [ms]", "frames timed"},
              rows);
  const std::string ref = data.reference_backend();
  rows.clear();
  for (const std::string& b : data.backends) {
    if (b == ref) continue;
    for (const std::string& mode : data.modes) {
      double worst_mean = 0, worst_cov = 0, worst_pos = 0;
      std::size_t compared = 0, identical = 0, frames = 0, computed = 0, checked = 0;
      for (const RunData& r : data.runs) {
        if (r.recording != rec.id || r.backend != b || r.mode != mode) continue;
        const RunData* base =
            data.find(rec.id, r.tracker_filter(), r.scans_per_frame, mode, ref, r.radius_m);
        if (!base) continue;
        ++compared;
        frames += r.frames;
        computed += r.frames_computed;
        checked += r.frames_compared;
        worst_mean = std::max(worst_mean, std::abs(r.ape.mean - base->ape.mean));
        worst_cov = std::max(worst_cov, std::abs(r.quality.coverage - base->quality.coverage));
        const double d = max_estimate_difference(r, *base);
        worst_pos = std::max(worst_pos, d);
        identical += d == 0;
      }
      if (compared == 0) continue;
      const bool approx = std::find(approximate.begin(), approximate.end(), b) != approximate.end();
      rows.push_back({b, mode, approx ? "approximate" : "exact", std::to_string(compared),
                      std::to_string(frames), std::to_string(computed), std::to_string(checked),
                      std::to_string(identical), fixed(worst_pos, 5), fixed(worst_mean, 5),
                      fixed(worst_cov * 100, 2)});
    }
  }
  if (!rows.empty()) {
    doc.paragraph("Accuracy against " + ref +
                  " (every filter, N and radius of the mode): runs "
                  "whose estimates are identical frame by frame, the largest difference of an "
                  "estimate, of the mean APE and of the coverage (percentage points). An exact "
                  "backend computes only its first frames (sweep --verify-frames), checked frame "
                  "by frame against brute force, and is then given brute force's frames: "
                  "\"computed\" counts the frames its own backend produced, \"compared\" those "
                  "checked; only those frames are a comparison, the rest is brute force's.");
    doc.table({"backend", "mode", "kind", "runs", "frames", "computed", "compared", "identical",
               "max |Δ estimate| [m]", "max |Δ mean APE| [m]", "max |Δ coverage| [pp]"},
              rows);
  }
}

// The radii swept, or each profile's own as its runs ran ("paper 0.5, authors 0.2").
template <class Values>
std::string joined(const Values& values) {  // "a, b, c"
  std::ostringstream out;
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  return out.str();
}

std::string radii_text(const SweepData& data) {
  if (data.radii != std::vector<double>{kOwnRadius}) return joined(data.radii);
  std::vector<std::string> trackers, own;
  for (const RunData& r : data.runs)
    if (std::find(trackers.begin(), trackers.end(), r.tracker) == trackers.end()) {
      trackers.push_back(r.tracker);
      std::ostringstream radius;
      radius << (r.tracker.empty() ? "" : r.tracker + " ") << r.radius_m;
      own.push_back(radius.str());
    }
  return "each profile's own" + (own.empty() ? std::string() : ": " + joined(own));
}

std::string folders_text(const ReportOptions& options) {
  std::vector<std::string> folders;
  for (const fs::path& dir : options.sweep_dirs) folders.push_back(dir.string());
  return joined(folders);
}

// The recordings of the first folder: the ones with trajectory images.
bool in_first_folder(const SweepData& data, const std::string& id) {
  for (const auto& r : data.manifest.at("recordings"))
    if (r.at("id") == id) return true;
  return false;
}

// A value of the sweep's info for people: text as it is, a measured number to 3 significant
// digits (93.8 s, not 93.806001282).
std::string readable(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return plot::rounded(v.get<double>());
  return v.dump();
}

void summary(Document& doc, const SweepData& data, const ReportOptions& options) {
  const nlohmann::json& info = data.info;
  auto get = [&](const char* key) -> std::string {
    if (!info.contains(key)) return "—";
    return readable(info.at(key));
  };
  const nlohmann::json* machine = &info;
  nlohmann::json first;
  if (info.contains("merged_from") && !info.at("merged_from").empty()) {
    first = info.at("merged_from").at(0);
    machine = &first;
  }
  auto m = [&](const char* key) -> std::string {
    if (!machine->contains(key)) return "—";
    return readable(machine->at(key));
  };
  std::string recordings;
  for (const RecordingData& rec : data.recordings)
    recordings += (recordings.empty() ? "" : ", ") + rec.name + " (" +
                  std::to_string(rec.scan_count) + " scans, " + fixed(rec.duration_s, 1) + " s, " +
                  std::to_string(rec.points) + " points)";
  std::vector<std::string> scans_labels;
  for (const ScanCount n : data.scans_per_frame) scans_labels.push_back(n.label());
  doc.table({"item", "value"},
            {{"sweep folders", folders_text(options)},
             {"recordings", recordings},
             {"filters", joined(data.filter_labels())},
             {"N (scans per frame)", joined(scans_labels)},
             {"modes", joined(data.modes)},
             {"backends", joined(data.backends)},
             {"radii [m]", radii_text(data)},
             {"combinations", std::to_string(data.runs.size()) + " finished, " +
                                  std::to_string(data.missing) + " missing"},
             {"sweep date (UTC)", m("date")},
             {"sweep commit", m("commit")},
             {"machine", m("cpu") + ", " + m("nproc") + " cores"},
             {"threads", m("threads")},
             {"accuracy pass [s]", m("accuracy_pass_s")},
             {"timing pass [s]", m("timing_pass_s")},
             {"shards merged", info.contains("shards") ? get("shards") : "—"},
             {"report date (UTC)", engine::utc_now()},
             {"report commit", engine::git_commit().empty() ? "—" : engine::git_commit()}});
}

// The all-targets sweeps' section (several_targets.hpp), when any ran.
template <class Keep>
void several_targets(Document& doc, const SweepData& data, Keep keep) {
  if (data.all_targets_runs.empty()) return;
  several_targets_text(doc, data);
  if (std::optional<Png> png = idf1_figure(data)) doc.image(keep(std::move(*png)));
}

// figures/ (staged, swapped in whole), report.md, report.html and the results files.
void write_files(const ReportOptions& options, const Document& doc,
                 const std::vector<std::unique_ptr<Png>>& pngs, const SweepData& data,
                 const nlohmann::json& dataset);

}  // namespace

ReportOutcome write_report(const ReportOptions& options) {
  const SweepData data = load_sweeps(options.sweep_dirs);
  ReportOutcome outcome;
  outcome.runs = data.runs.size();
  outcome.missing = data.missing;
  outcome.all_targets_runs = data.all_targets_runs.size();

  std::vector<std::unique_ptr<Png>> pngs;  // stable addresses for the Document
  auto keep = [&](Png png) -> const Png& {
    pngs.push_back(std::make_unique<Png>(std::move(png)));
    return *pngs.back();
  };
  if (data.runs.empty() && !data.all_targets_runs.empty()) {
    // Only all-targets sweeps: none of the single-target sections has anything to show.
    Document doc;
    doc.heading(1, "uavtrack sweep report");
    doc.paragraph("Sweep folders: " + folders_text(options) + ".");
    several_targets(doc, data, keep);
    write_files(options, doc, pngs, data, nlohmann::json::object());
    outcome.figures = pngs.size();
    return outcome;
  }
  const std::vector<std::string> approximate = approximate_backends(data);
  const double radius = data.radii.empty() ? kOwnRadius : data.radii.front();

  const std::vector<Aggregate> all = aggregates(data);
  const std::vector<DatasetClaim> dataset_claimed = dataset_claims(data);
  std::vector<const Png*> glance;
  for (Png& png : glance_figures(data, all)) glance.push_back(&keep(std::move(png)));

  Document doc;
  doc.heading(1, "uavtrack sweep report");
  at_a_glance(doc, data, all, dataset_claimed, glance);
  doc.heading(2, "Over the dataset");
  doc.paragraph(
      "The recordings grouped by the UAV they watch (the target model of their "
      "metadata) and by scene, backend " +
      data.reference_backend() + ".");
  dataset_tables(doc, data, all);
  if (const std::vector<TargetPointsRow> points = target_points_by_range(data); !points.empty()) {
    doc.heading(3, "Points on the target against range");
    target_points_table(doc, points);
    for (Png& png : target_points_figures(points)) doc.image(keep(std::move(png)));
  }

  doc.heading(2, "Summary");
  doc.paragraph(
      "Multi-scan integration for LiDAR-based UAV tracking (after Catalano, Peña "
      "Queralta and Westerlund, 2023): every filter × integration rate N × mode × "
      "backend over the recordings below; then the details, recording by recording.");
  summary(doc, data, options);
  doc.heading(2, "Accuracy (the paper's Table 1)");
  accuracy_tables(doc, data);
  doc.heading(2, "The paper's claims, one by one");
  claims_table(doc, data);

  doc.heading(2, "APE boxplots");
  for (const RecordingData& rec : data.recordings)
    doc.image(keep(boxplot_figure(data, rec.id, radius)));
  if (data.recordings.size() > 1) doc.image(keep(boxplot_figure(data, "", radius)));

  doc.heading(2, "Error over time");
  for (const RecordingData& rec : data.recordings)
    doc.image(keep(error_over_time_figure(data, rec, radius)));

  doc.heading(2, "Backends: latency and accuracy");
  doc.paragraph(
      "How latency is measured: after the parallel accuracy pass, a separate single-threaded "
      "timing pass runs one tracker (the group's first filter) per (recording, N, mode, "
      "backend) over a prefix of the recording (a short probe sizes it to about a fixed time "
      "budget, at most a few hundred frames) and records the steady-clock wall time of each "
      "frame's window update + build, radius search and filter step. Nothing else of the sweep "
      "runs meanwhile, so the figures are not inflated by tasks competing for the core, the "
      "caches or memory bandwidth, as wall times from the parallel pass would be. They are "
      "measurements, not results: they live under timing/ in the sweep folder, outside the "
      "byte-identical result files.");
  for (const RecordingData& rec : data.recordings) {
    if (data.recordings.size() > 1) doc.heading(3, rec.name);
    if (auto png = latency_figure(data, rec.id)) doc.image(keep(std::move(*png)));
    if (auto png = backend_accuracy_figure(data, rec.id, radius, approximate))
      doc.image(keep(std::move(*png)));
    backend_tables(doc, data, rec, approximate);
  }

  if (options.trajectories) {
    doc.heading(2, "Trajectories");
    doc.paragraph("Each profile's best and worst configuration per recording (backend " +
                  data.reference_backend() + ", " + radius_text(radius) +
                  "): top view and altitude over time.");
    for (const RecordingData& rec : data.recordings) {
      if (!in_first_folder(data, rec.id)) continue;
      const std::vector<GalleryPick> picks = gallery_picks(data, rec, radius);
      if (picks.empty()) continue;
      doc.image(keep(trajectory_gallery_figure(data, rec, picks)));
      doc.table(gallery_header(), gallery_rows(picks));
    }
  }

  several_targets(doc, data, keep);

  doc.heading(2, "Settings");
  doc.code(data.manifest.at("base").dump(2));
  write_files(options, doc, pngs, data, dataset_json(data, all, dataset_claimed));
  outcome.figures = pngs.size();
  return outcome;
}

namespace {

void write_files(const ReportOptions& options, const Document& doc,
                 const std::vector<std::unique_ptr<Png>>& pngs, const SweepData& data,
                 const nlohmann::json& dataset) {
  // The report folder may hold other things (make bench keeps the sweep and the benchmark JSON
  // there), so it is not replaced whole: figures/ is staged and swapped in as one directory,
  // then every file beside it is written atomically.
  fs::create_directories(options.out_dir);
  const fs::path staged = create_staging_directory(options.out_dir / "figures");
  try {
    for (const auto& png : pngs)
      write_file_atomically(staged / fs::path(png->file).lexically_relative("figures"),
                            [&](std::ostream& out) {
                              out.write(reinterpret_cast<const char*>(png->bytes.data()),
                                        static_cast<std::streamsize>(png->bytes.size()));
                            });
    replace_directory(staged, options.out_dir / "figures");
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staged, ignored);
    throw;
  }
  write_text_atomically(options.out_dir / "report.md", doc.markdown());
  write_text_atomically(options.out_dir / "report.html", doc.html("uavtrack sweep report"));
  results_files(data, options.out_dir, dataset);
  several_targets_csv(data, options.out_dir);
}

}  // namespace

}  // namespace uavtrack::report
