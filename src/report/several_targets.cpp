#include "several_targets.hpp"

#include <algorithm>
#include <sstream>

#include "figure_kit.hpp"
#include "results_files.hpp"
#include "uavtrack/io/atomic_file.hpp"

namespace uavtrack::report {
namespace fs = std::filesystem;

namespace {

// The rows' order: recording, profile, mode (the paper's tumbling first), N.
std::vector<const AllTargetsRunData*> ordered(const SweepData& data) {
  std::vector<const AllTargetsRunData*> runs;
  for (const AllTargetsRunData& r : data.all_targets_runs) runs.push_back(&r);
  std::stable_sort(runs.begin(), runs.end(), [](const auto* a, const auto* b) {
    const bool a_sliding = a->mode != "tumbling", b_sliding = b->mode != "tumbling";
    return std::tie(a->recording_name, a->tracker, a_sliding, a->mode, a->scans_per_frame) <
           std::tie(b->recording_name, b->tracker, b_sliding, b->mode, b->scans_per_frame);
  });
  return runs;
}

std::string line_label(const AllTargetsRunData& r) {
  return r.tracker.empty() ? r.recording_name : r.recording_name + " (" + r.tracker + ")";
}

}  // namespace

std::vector<std::string> several_targets_header() {
  return {"recording", "tracker", "N", "mode", "MOTA", "MOTP", "IDF1", "HOTA", "DetA", "AssA",
          "ID switches", "fragmentations", "tracks born"};
}

std::vector<std::vector<std::string>> several_targets_rows(const SweepData& data) {
  std::vector<std::vector<std::string>> rows;
  for (const AllTargetsRunData* r : ordered(data))
    rows.push_back({r->recording_name, r->tracker.empty() ? r->filter : r->tracker + " " + r->filter,
                    r->scans_per_frame.label(), r->mode, fixed(r->mota, 3), fixed(r->motp, 3),
                    fixed(r->idf1, 3), fixed(r->hota, 3), fixed(r->det_a, 3), fixed(r->ass_a, 3),
                    std::to_string(r->id_switches), std::to_string(r->fragmentations),
                    std::to_string(r->tracks)});
  return rows;
}

void several_targets_text(Document& doc, const SweepData& data) {
  doc.heading(2, "Several targets");
  doc.paragraph(
      "Every target of each multi-target recording tracked at once (sweep --all-targets, as "
      "`uavtrack run --all-targets`: births, M-of-N confirmation, deletion; each target starts "
      "as a track at its listed start) and scored against every target's ground truth at the "
      "tracker's frames, as TrackEval computes CLEAR-MOT, Identity and HOTA with a 3D "
      "Euclidean similarity (1 - d / 2 m: a match within 1 m). MOTP is that similarity's mean "
      "over the matches (1 = on the target), not metres; HOTA, DetA and AssA are means over "
      "the localisation thresholds. MOTA and IDF1 count every frame with ground truth, so a "
      "target resting unseen before take-off counts as missed. Tracks born: the confirmed "
      "tracks (identities handed out; births never confirmed are not counted).");
  doc.table(several_targets_header(), several_targets_rows(data));
}

std::optional<Png> idf1_figure(const SweepData& data) {
  if (data.all_targets_runs.empty()) return std::nullopt;
  std::vector<std::string> modes, lines;
  std::vector<ScanCount> scans;
  for (const AllTargetsRunData* r : ordered(data)) {
    if (std::find(modes.begin(), modes.end(), r->mode) == modes.end()) modes.push_back(r->mode);
    if (std::find(lines.begin(), lines.end(), line_label(*r)) == lines.end())
      lines.push_back(line_label(*r));
    if (std::find(scans.begin(), scans.end(), r->scans_per_frame) == scans.end())
      scans.push_back(r->scans_per_frame);
  }
  std::vector<plot::LegendEntry> legend;
  for (std::size_t k = 0; k < lines.size(); ++k)
    legend.push_back({lines[k], {plot::category_colour(k), 1.8, plot::Marker::circle, 3.5}});
  const int cols = static_cast<int>(modes.size());
  plot::Figure figure(std::min(kit::kMaxWidth, 80 + 620 * cols), 40 + 60 + 360);
  figure.suptitle("Every target at once: IDF1 against N");
  const int top = 36 + figure.legend_row(legend, 36) + 4;
  for (int m = 0; m < cols; ++m) {
    plot::Axes ax(figure, figure.cell(1, cols, 0, m, top));
    ax.title(kit::mode_title(modes[static_cast<std::size_t>(m)]))
        .x_label("scans integrated N (log)")
        .y_label("IDF1")
        .x_range(kit::n_range(scans), true)
        .y_range({0, 1.02});
    ax.draw_frame();
    for (std::size_t k = 0; k < lines.size(); ++k) {
      std::vector<double> xs, ys;
      for (const AllTargetsRunData* r : ordered(data))
        if (line_label(*r) == lines[k] && r->mode == modes[static_cast<std::size_t>(m)]) {
          xs.push_back(r->scans_per_frame.n());
          ys.push_back(r->idf1);
        }
      ax.line(xs, ys, legend[k].style);
    }
  }
  return kit::finish(figure, "figures/all_targets_idf1.png", "IDF1 against N, every target at once",
                     "IDF1 of the multi-target tracker (every target of the recording at once) "
                     "against the scans integrated per frame, a line per recording.");
}

nlohmann::json several_targets_json(const SweepData& data) {
  nlohmann::json rows = nlohmann::json::array();
  for (const AllTargetsRunData* r : ordered(data))
    rows.push_back({{"recording", r->recording_name},
                    {"recording_id", r->recording},
                    {"tracker", r->tracker},
                    {"filter", r->filter},
                    {"scans", json_io::write(r->scans_per_frame)},
                    {"mode", r->mode},
                    {"targets", r->targets},
                    {"frames", r->frames},
                    {"MOTA", r->mota},
                    {"MOTP", r->motp},
                    {"IDF1", r->idf1},
                    {"HOTA", r->hota},
                    {"DetA", r->det_a},
                    {"AssA", r->ass_a},
                    {"IDSW", r->id_switches},
                    {"Frag", r->fragmentations},
                    {"tracks", r->tracks},
                    {"hash", r->hash}});
  return rows;
}

void several_targets_csv(const SweepData& data, const fs::path& dir) {
  const fs::path path = dir / "results-all-targets.csv";
  if (data.all_targets_runs.empty()) {
    std::error_code ignored;  // an earlier report's: not this one's results
    fs::remove(path, ignored);
    return;
  }
  std::ostringstream csv;
  csv << "recording,recording_id,tracker,filter,scans,mode,targets,frames,MOTA,MOTP,IDF1,HOTA,"
         "DetA,AssA,IDSW,Frag,tracks,hash\n";
  for (const AllTargetsRunData* r : ordered(data))
    csv << r->recording_name << ',' << r->recording << ',' << r->tracker << ',' << r->filter << ','
        << r->scans_per_frame.label() << ',' << r->mode << ',' << r->targets << ',' << r->frames
        << ',' << fixed(r->mota, 9) << ',' << fixed(r->motp, 9) << ',' << fixed(r->idf1, 9) << ','
        << fixed(r->hota, 9) << ',' << fixed(r->det_a, 9) << ',' << fixed(r->ass_a, 9) << ','
        << r->id_switches << ',' << r->fragmentations << ',' << r->tracks << ',' << r->hash
        << '\n';
  write_text_atomically(path, csv.str());
}

}  // namespace uavtrack::report
