#include "uavtrack/eval/preflight.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

// Less than this share of the scans' time span covered by the ground truth: the clocks differ.
constexpr double kMinOverlapShare = 0.1;
// The start may lie this far outside the returns' box (the target's own returns are in it, but a
// UAV sitting on the floor may be below the view).
constexpr double kExtentMarginM = 0.5;

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char s[160];
  std::snprintf(s, sizeof s, pattern, a, b, c);
  return s;
}

std::optional<PreflightProblem> clock_problem(const Recording& rec) {
  const Trajectory& gt = rec.ground_truth();
  const double s0 = rec.scan(0).start_s();
  const double s1 = rec.scan(rec.scan_count() - 1).start_s() + rec.meta().scan_period_s;
  const double g0 = gt.stamps.front(), g1 = gt.stamps.back();
  const double overlap = std::min(s1, g1) - std::max(s0, g0);
  if (overlap >= kMinOverlapShare * (s1 - s0)) return std::nullopt;
  return PreflightProblem{
      "ground truth",
      format("the ground truth (%.3f to %.3f s) and the points", g0, g1) +
          format(" (%.3f to %.3f s) do not overlap in time: the clocks differ by about", s0, s1) +
          format(" %.3f s: run `uavtrack calibrate`", g0 - s0)};
}

std::optional<PreflightProblem> start_problem(const Recording& rec, std::size_t scans) {
  const RecordingMeta& meta = rec.meta();
  if (in_field_of_view(meta, meta.initial_position_world)) return std::nullopt;
  Eigen::AlignedBox3d box;
  for (std::size_t k = 0; k < std::min(scans, rec.scan_count()); ++k) {
    const ScanView scan = rec.scan(k);
    for (std::size_t i = 0; i < scan.size(); ++i)
      if (scan.x[i] != 0 || scan.y[i] != 0 || scan.z[i] != 0)  // Livox no-returns sit at 0
        box.extend(Eigen::Vector3d(scan.x[i], scan.y[i], scan.z[i]));
  }
  const Eigen::Vector3d p =
      Eigen::Affine3d(meta.sensor_to_world).inverse() * meta.initial_position_world;
  if (!box.isEmpty() && box.exteriorDistance(p) <= kExtentMarginM) return std::nullopt;
  std::string where_points = "no returns";
  if (!box.isEmpty())
    where_points = format("x %.1f to %.1f", box.min().x(), box.max().x()) +
                   format(", y %.1f to %.1f", box.min().y(), box.max().y()) +
                   format(", z %.1f to %.1f", box.min().z(), box.max().z());
  return PreflightProblem{
      "initial_position_world",
      format("the start position, (%.1f, %.1f, %.1f) in the sensor frame,", p.x(), p.y(), p.z()) +
          " lies outside the sensor's field of view and outside the points (" + where_points +
          "): is sensor_to_world missing? (`uavtrack calibrate` finds it)"};
}

}  // namespace

std::vector<PreflightProblem> preflight(const Recording& recording, std::size_t scans_for_extent) {
  std::vector<PreflightProblem> problems;
  if (recording.scan_count() == 0 || recording.ground_truth().empty()) return problems;
  if (auto p = clock_problem(recording)) problems.push_back(std::move(*p));
  if (auto p = start_problem(recording, scans_for_extent)) problems.push_back(std::move(*p));
  return problems;
}

}  // namespace uavtrack
