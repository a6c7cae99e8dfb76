#include "uavtrack/engine/run_record.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace uavtrack::engine {
namespace {

double rounded(double v, double scale) {
  return std::round(v * scale) / scale;
}

nlohmann::json percentiles(const Percentiles& p) {
  return {{"p50", p.p50}, {"p95", p.p95}, {"p99", p.p99}, {"max", p.max}};
}

}  // namespace

nlohmann::json run_record(const Combination& c, const RecordingInfo& recording,
                          const std::vector<FrameResult>& frames, const RunEvaluation& ev,
                          const std::string& code, const FrameSource& source) {
  // The error of each frame from the association (frames without a ground-truth match: null).
  std::vector<double> error(ev.estimate_world.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < ev.ape.association.est_index.size() && k < ev.ape.errors.size(); ++k)
    if (ev.ape.association.est_index[k] < error.size())
      error[ev.ape.association.est_index[k]] = ev.ape.errors[k];
  nlohmann::json t = nlohmann::json::array(), x = t, y = t, z = t, e = t, detected = t, points = t;
  for (std::size_t k = 0; k < ev.estimate_world.size(); ++k) {
    const Eigen::Vector3d& p = ev.estimate_world.positions[k];
    t.push_back(rounded(ev.estimate_world.stamps[k], 1e6));
    x.push_back(rounded(p.x(), 1e5));
    y.push_back(rounded(p.y(), 1e5));
    z.push_back(rounded(p.z(), 1e5));
    if (std::isfinite(error[k]))
      e.push_back(rounded(error[k], 1e5));
    else
      e.push_back(nullptr);
  }
  for (const FrameResult& f : frames) {
    if (!f.tracked) continue;  // per estimate, as t, x, y, z
    detected.push_back(f.detected ? 1 : 0);
    points.push_back(f.points);
  }
  const ApeStats& a = ev.ape;
  const TrackQuality& q = ev.quality;
  nlohmann::json record = {{"hash", c.hash},
                           {"identity", c.identity},
                           {"code", code},
                           {"recording", recording.id},
                           {"filter", to_string(c.config.filter)},
                           {"scans", scans_json(scans_of(c.config))},
                           {"mode", mode_name(c.config.integration.sliding)},
                           {"backend", c.config.backend},
                           {"radius_m", c.config.radius_m},
                           {"config", to_json(c.config)},
                           {"ape",
                            {{"rmse", a.rmse},
                             {"mean", a.mean},
                             {"median", a.median},
                             {"std", a.std},
                             {"min", a.min},
                             {"max", a.max},
                             {"matched", a.matched}}},
                           {"quality",
                            {{"coverage", q.coverage},
                             {"loss_events", q.loss_events},
                             {"time_to_first_loss_s", q.time_to_first_loss_s},
                             {"detection_rate", q.detection_rate},
                             {"points_per_detection", q.points_per_detection},
                             {"observable", to_json(q.observable)}}},
                           {"frames",
                            {{"count", frames.size()},
                             {"computed_by_backend", source.computed},
                             {"compared_with_brute", source.compared},
                             {"t", t},
                             {"x", x},
                             {"y", y},
                             {"z", z},
                             {"error", e},
                             {"detected", detected},
                             {"points", points}}}};
  if (!c.tracker.empty()) record["tracker"] = c.tracker;
  return record;
}

nlohmann::json recording_record(const RecordingInfo& info, const Recording& recording) {
  const Trajectory& gt = recording.ground_truth();
  nlohmann::json t = nlohmann::json::array(), x = t, y = t, z = t;
  for (std::size_t k = 0; k < gt.size(); ++k) {
    t.push_back(rounded(gt.stamps[k], 1e6));
    x.push_back(rounded(gt.positions[k].x(), 1e5));
    y.push_back(rounded(gt.positions[k].y(), 1e5));
    z.push_back(rounded(gt.positions[k].z(), 1e5));
  }
  const RecordingMeta& meta = recording.meta();
  return {{"id", info.id},
          {"name", info.name},
          {"scans", info.scan_count},
          {"points", info.points},
          {"duration_s", info.duration_s},
          {"scan_period_s", meta.scan_period_s},
          {"sensor", meta.sensor.model},
          {"target", meta.target.name},
          {"provenance", meta.provenance},
          {"ground_truth", {{"t", t}, {"x", x}, {"y", y}, {"z", z}}}};
}

nlohmann::json timing_record(const Group& g, const RecordingInfo& recording,
                             const Combination& timed, std::size_t frames,
                             const LatencyStats& latency, const std::string& code) {
  const TrackerConfig& config = timed.config;
  nlohmann::json record = {
      {"group", g.hash},
      {"code", code},
      {"recording", recording.id},
      {"scans", scans_json(g.scans_per_frame)},
      {"mode", mode_name(g.sliding)},
      {"backend", g.backend},
      {"filter", to_string(config.filter)},
      {"radius_m", config.radius_m},
      {"frames_timed", frames},
      {"method",
       "single-threaded timing pass after the parallel accuracy pass; steady-clock wall time "
       "per frame over a prefix of the recording"},
      {"latency_s",
       {{"integrate", percentiles(latency.integrate)},
        {"search", percentiles(latency.search)},
        {"filter", percentiles(latency.filter)},
        {"total", percentiles(latency.total)}}}};
  if (g.extra_scans != 0) record["extra_scans"] = g.extra_scans;
  if (g.scans_per_frame == kAdaptiveScans) record["run"] = timed.hash;
  return record;
}

}  // namespace uavtrack::engine
