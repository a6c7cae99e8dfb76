#include "run_all_targets.hpp"

#include <filesystem>
#include <iostream>
#include <regex>

#include "command.hpp"
#include "mot_print.hpp"
#include "run_outputs.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/core/shortest_text.hpp"
#include "uavtrack/eval/all_targets.hpp"

namespace uavtrack::cli {
namespace {

namespace fs = std::filesystem;

std::string track_file(std::size_t id) {
  return "track_" + std::to_string(id) + ".tum";
}

// One row per confirmed track: its lifecycle and how much it saw.
void write_tracks_csv(std::ostream& out, const MultiTargetRun& run) {
  out << "id,born_s,confirmed_s,ended_s,end,outputs,detections,points,file\n";
  for (const TargetTrack& t : run.tracks)
    out << t.id << ',' << shortest_text(t.born_s) << ',' << shortest_text(t.confirmed_s) << ','
        << shortest_text(t.ended_s) << ',' << to_string(t.end) << ',' << t.stamps_s.size() << ','
        << t.detections << ',' << t.points << ',' << track_file(t.id) << '\n';
}

}  // namespace

int run_all_targets(AllTargetsRun r) {
  const TrackableRecording tracked(Recording::open(r.recording));
  const AllTargetsEvaluation e =
      evaluate_all_targets(tracked, r.config, r.lifecycle, r.starts_known);
  const MultiTargetRun& run = e.run;
  const std::vector<Trajectory>& tracks = e.tracks_world;
  const MotMetrics& m = e.metrics;
  const MotTargets& targets = e.targets;

  nlohmann::json summary = {{"recording", fs::path(r.recording).filename().string()},
                            {"tracker", r.tracker},
                            {"config", to_json(r.config)},
                            {"targets", targets.names},
                            {"frames", run.frame_stamps_s.size()},
                            {"starts_known", r.starts_known},
                            {"tracks", run.tracks.size()},
                            {"tentative_dropped", run.tentative_dropped},
                            {"metrics", to_json(m)},
                            {"summary", mot_summary(m)}};
  require_finite(summary, r.recording);

  std::vector<std::pair<std::string, FileWriter>> files;
  for (std::size_t k = 0; k < tracks.size(); ++k)
    files.emplace_back(track_file(run.tracks[k].id),
                       [&tracks, k](std::ostream& out) { write_tum(out, tracks[k]); });
  files.emplace_back("tracks.csv", [&](std::ostream& out) { write_tracks_csv(out, run); });
  files.emplace_back("summary.json", [&](std::ostream& out) { out << summary.dump(2) << "\n"; });
  static const std::regex earlier_track(R"(track_[0-9]+\.tum)");
  write_outputs(r.output, files,
                [](const std::string& name) { return std::regex_match(name, earlier_track); });

  std::cout << r.output << ": " << run.frame_stamps_s.size() << " frames, " << run.tracks.size()
            << " tracks (" << run.tentative_dropped << " births never confirmed)\n";
  print_mot(m, targets.names.size(), tracks.size(), "frames at the tracker's stamps");
  return 0;
}

}  // namespace uavtrack::cli
