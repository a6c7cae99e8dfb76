#include "sweep_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack::report {
namespace fs = std::filesystem;
using engine::ResultStore;

namespace {

std::vector<double> numbers(const nlohmann::json& j) {
  std::vector<double> out;
  out.reserve(j.size());
  for (const auto& v : j)
    out.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return out;
}

Series series(const nlohmann::json& j) {
  return {numbers(j.at("t")), numbers(j.at("x")), numbers(j.at("y")), numbers(j.at("z"))};
}

// The "scans" of a run, timing or manifest file: N or "adaptive" (ScanCount's JSON form), by
// the field reader, whose error names the file and the key.
template <class T>
void read_scans(const nlohmann::json& j, const fs::path& file, T& out) {
  json_io::Reader(j, file)("scans", out, json_io::required);
}

RunData parse_run(const nlohmann::json& j, const fs::path& file) {
  RunData r;
  r.hash = j.at("hash");
  r.recording = j.at("recording");
  r.tracker = j.value("tracker", "");  // a profile swept (--trackers) names its runs
  r.filter = j.at("filter");
  r.mode = j.at("mode");
  r.backend = j.at("backend");
  read_scans(j, file, r.scans_per_frame);
  r.radius_m = j.at("radius_m");
  json_io::read(j.at("ape"), file, r.ape, "ape");
  json_io::read(j.at("quality"), file, r.quality, "quality");
  const auto& f = j.at("frames");
  r.estimate = series(f);
  r.error = numbers(f.at("error"));
  for (const auto& d : f.at("detected")) r.detected.push_back(d.get<int>() != 0);
  r.frames = f.at("count");
  r.frames_computed = f.value("computed_by_backend", r.frames);
  r.frames_compared = f.value("compared_with_brute", std::size_t{0});
  return r;
}

AllTargetsRunData parse_all_targets_run(const nlohmann::json& j, const fs::path& file,
                                        const std::map<std::string, std::string>& names) {
  AllTargetsRunData r;
  r.hash = j.at("hash");
  r.recording = j.at("recording");
  const auto name = names.find(r.recording);
  r.recording_name = name == names.end() ? r.recording : name->second;
  r.tracker = j.value("tracker", "");
  r.filter = j.at("filter");
  r.mode = j.at("mode");
  read_scans(j, file, r.scans_per_frame);
  const nlohmann::json& s = j.at("summary");
  r.mota = s.at("MOTA");
  r.idf1 = s.at("IDF1");
  r.hota = s.at("HOTA");
  r.det_a = s.at("DetA");
  r.ass_a = s.at("AssA");
  r.id_switches = s.at("IDSW");
  r.fragmentations = s.at("Frag");
  r.motp = j.at("metrics").at("CLEAR").at("MOTP");
  r.tracks = j.at("tracks");
  r.targets = j.at("targets").size();
  r.frames = j.at("frames");
  return r;
}

// An all-targets sweep's folder: its runs are multi-target ones, its recordings only name them.
void load_all_targets_runs(SweepData& data, const ResultStore& store) {
  std::map<std::string, std::string> names;
  for (const auto& r : data.manifest.at("recordings")) names[r.at("id")] = r.at("name");
  for (const auto& hash : data.manifest.at("runs")) {
    const fs::path path = store.run_path(hash.get<std::string>());
    if (!fs::exists(path)) {
      ++data.missing;
      continue;
    }
    try {
      data.all_targets_runs.push_back(
          parse_all_targets_run(ResultStore::read_json(path), path, names));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path, "run", e.what());
    }
  }
}

}  // namespace

TrackQuality unrecorded_quality() {
  TrackQuality q;
  q.observable.coverage = q.observable.max_reacquire_s = q.observable.false_track_s = NAN;
  return q;
}

const RunData* SweepData::find(const std::string& recording, const TrackerFilter& filter,
                               ScanCount n,
                               const std::string& mode, const std::string& backend,
                               double radius) const {
  for (const RunData& r : runs)
    if (r.recording == recording && r.tracker_filter() == filter && r.scans_per_frame == n &&
        r.mode == mode && r.backend == backend && radius_matches(r.radius_m, radius))
      return &r;
  return nullptr;
}

bool radius_matches(double run_radius_m, double radius) {
  return radius == kOwnRadius || run_radius_m == radius;
}

std::string radius_text(double radius) {
  if (radius == kOwnRadius) return "each profile's radius";
  char text[48];
  std::snprintf(text, sizeof text, "radius %.2f m", radius);
  return text;
}

const TimingData* SweepData::timing(const std::string& recording, ScanCount n,
                                    const std::string& mode,
                                    const std::string& backend) const {
  for (const TimingData& t : timings)
    if (t.recording == recording && t.scans_per_frame == n && t.mode == mode &&
        t.backend == backend)
      return &t;
  return nullptr;
}

const TimingData* SweepData::timing_of(const RunData& run) const {
  if (!run.scans_per_frame.is_adaptive())
    return timing(run.recording, run.scans_per_frame, run.mode, run.backend);
  for (const TimingData& t : timings)
    if (t.run == run.hash) return &t;
  return nullptr;
}

std::string SweepData::reference_backend() const {
  if (backends.empty() ||
      std::find(backends.begin(), backends.end(), kReferenceBackend) != backends.end())
    return std::string(kReferenceBackend);
  return backends.front();
}

std::vector<std::string> SweepData::filter_labels() const {
  std::vector<std::string> labels;
  for (const TrackerFilter& f : filters) labels.push_back(f.label());
  return labels;
}

SweepData load_sweep(const fs::path& dir) {
  const fs::path manifest_path = dir / "sweep.json";
  if (!fs::exists(manifest_path))
    throw InputError(dir, "sweep.json", "not a sweep folder (run `uavtrack sweep -o DIR` first)");
  SweepData data;
  data.manifest = ResultStore::read_json(manifest_path);
  const ResultStore store(dir);
  if (data.manifest.contains("all_targets")) {
    try {
      load_all_targets_runs(data, store);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(manifest_path, "manifest", e.what());
    }
    if (fs::exists(store.info_path())) data.info = ResultStore::read_json(store.info_path());
    return data;
  }
  try {
    const auto filters = data.manifest.at("filters").get<std::vector<std::string>>();
    std::vector<std::string> trackers{""};  // without --trackers: the filters alone
    if (const auto t = data.manifest.find("trackers"); t != data.manifest.end()) {
      trackers.clear();
      for (const auto& [name, config] : t->items()) trackers.push_back(name);
    }
    for (const std::string& tracker : trackers)
      for (const std::string& f : filters) data.filters.push_back({tracker, f});
    data.modes = data.manifest.at("modes").get<std::vector<std::string>>();
    data.backends = data.manifest.at("backends").get<std::vector<std::string>>();
    read_scans(data.manifest, manifest_path, data.scans_per_frame);
    data.radii = data.manifest.at("radii").get<std::vector<double>>();
    if (data.radii.empty()) data.radii = {kOwnRadius};
    json_io::read(data.manifest.at("quality"), manifest_path, data.quality, "quality");
    for (const auto& r : data.manifest.at("recordings")) {
      RecordingData rec;
      rec.id = r.at("id");
      rec.name = r.at("name");
      rec.duration_s = r.at("duration_s");
      rec.scan_count = r.at("scans");
      rec.points = r.at("points");
      const fs::path path = store.recording_path(rec.id);
      if (fs::exists(path)) {
        const nlohmann::json summary = ResultStore::read_json(path);
        rec.ground_truth = series(summary.at("ground_truth"));
        rec.target = summary.value("target", "");
        const nlohmann::json provenance = summary.value("provenance", nlohmann::json::object());
        rec.scene = provenance.value("scene", nlohmann::json::object()).value("name", "");
        rec.sensor = summary.value("sensor", "");
        rec.sensor_approximate =
            provenance.value("sensor", nlohmann::json::object()).value("approximate", false);
        const std::string trajectory =
            provenance.value("trajectory", nlohmann::json::object()).value("hash", "");
        if (!trajectory.empty()) rec.flight = trajectory + " " + rec.scene + " " + rec.target;
        if (const auto tp = summary.find("target_points"); tp != summary.end()) {
          rec.has_target_points = true;
          rec.scan_period_s = summary.at("scan_period_s");
          rec.first_scan_s = tp->at("first_scan_s");
          rec.sensor_position = tp->at("sensor_position_world").get<std::array<double, 3>>();
          rec.hit_scans = tp->at("scans").get<std::vector<std::uint64_t>>();
          rec.hit_points = tp->at("points").get<std::vector<std::uint32_t>>();
          if (rec.hit_scans.size() != rec.hit_points.size())
            throw InputError(path, "target_points", "scans and points differ in length");
        }
      }
      data.recordings.push_back(std::move(rec));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(manifest_path, "manifest", e.what());
  }
  std::set<std::string> seen;
  for (const auto& hash : data.manifest.at("runs")) {
    // Two profiles of the same configuration plan one run twice (refused since): read it once.
    if (!seen.insert(hash.get<std::string>()).second) continue;
    const fs::path path = store.run_path(hash.get<std::string>());
    if (!fs::exists(path)) {
      ++data.missing;
      continue;
    }
    try {
      data.runs.push_back(parse_run(ResultStore::read_json(path), path));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path, "run", e.what());
    }
  }
  if (fs::exists(store.info_path())) data.info = ResultStore::read_json(store.info_path());
  if (fs::is_directory(dir / "timing")) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir / "timing"))
      if (entry.path().extension() == ".json" && entry.path().filename() != "sweep-info.json")
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& path : files) {
      try {
        const nlohmann::json j = ResultStore::read_json(path);
        // Timings of other code (a folder resumed after a rebuild) are not this sweep's.
        if (j.value("code", "") != data.manifest.value("code", "")) continue;
        // A profile's longer window (the authors' N + 1) is not the latency of N.
        if (j.value("extra_scans", 0) != 0) continue;
        TimingData t;
        t.recording = j.at("recording");
        t.mode = j.at("mode");
        t.backend = j.at("backend");
        t.filter = j.at("filter");
        t.run = j.value("run", "");
        read_scans(j, path, t.scans_per_frame);
        t.frames = j.at("frames_timed");
        json_io::read(j.at("latency_s"), path, t.latency, "latency_s");
        data.timings.push_back(std::move(t));
      } catch (const nlohmann::json::exception& e) {
        throw InputError(path, "timing", e.what());
      }
    }
  }
  return data;
}

namespace {

template <class T>
void append_new(std::vector<T>& into, const std::vector<T>& more) {
  for (const T& v : more)
    if (std::find(into.begin(), into.end(), v) == into.end()) into.push_back(v);
}

void add_sweep(SweepData& into, SweepData&& more) {
  append_new(into.filters, more.filters);
  append_new(into.modes, more.modes);
  append_new(into.backends, more.backends);
  append_new(into.scans_per_frame, more.scans_per_frame);
  append_new(into.radii, more.radii);
  for (RecordingData& rec : more.recordings)
    if (std::none_of(into.recordings.begin(), into.recordings.end(),
                     [&](const RecordingData& r) { return r.id == rec.id; }))
      into.recordings.push_back(std::move(rec));
  // A combination in two folders (the same recording swept twice alike) counts once.
  std::set<std::string> hashes;
  for (const RunData& r : into.runs) hashes.insert(r.hash);
  for (RunData& r : more.runs)
    if (hashes.insert(r.hash).second) into.runs.push_back(std::move(r));
  std::move(more.timings.begin(), more.timings.end(), std::back_inserter(into.timings));
  for (AllTargetsRunData& r : more.all_targets_runs)
    if (hashes.insert(r.hash).second) into.all_targets_runs.push_back(std::move(r));
  into.missing += more.missing;
}

}  // namespace

SweepData load_sweeps(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) throw UsageError("report: no sweep folder given");
  SweepData data = load_sweep(dirs.front());
  for (std::size_t k = 1; k < dirs.size(); ++k) add_sweep(data, load_sweep(dirs[k]));
  return data;
}

}  // namespace uavtrack::report
