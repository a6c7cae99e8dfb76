// The calibration's standard errors by a delete-a-block jackknife (calibration_steps.hpp).
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "calibration_steps.hpp"

namespace uavtrack::detail {
namespace {

// sqrt((n - 1) / n * sum |x_k - mean|^2): the jackknife's standard error.
template <class Value, class Norm2>
double spread(const std::vector<Value>& xs, Norm2 norm2) {
  const auto n = static_cast<double>(xs.size());
  Value mean = xs.front() - xs.front();
  for (const Value& x : xs) mean += x / n;
  double sum = 0;
  for (const Value& x : xs) sum += norm2(x - mean);
  return std::sqrt((n - 1) / n * sum);
}

}  // namespace

CalibrationUncertainty jackknife(std::span<const TrackSample> track, const Trajectory& gt,
                                 double offset, const Alignment& alignment, double threshold,
                                 std::size_t blocks, const CalibrationOptions& o) {
  std::vector<double> offsets;
  std::vector<Eigen::Vector3d> rotations, translations;  // axis-angle against the full fit
  std::vector<TrackSample> rest;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t from = b * track.size() / blocks, to = (b + 1) * track.size() / blocks;
    rest.assign(track.begin(), track.begin() + static_cast<long>(from));
    rest.insert(rest.end(), track.begin() + static_cast<long>(to), track.end());
    // As calibrate() refines, from the full fit: a leave-one-out estimate lies within a few
    // standard errors of it, so +-20 ms at 5 ms, then to a fraction of a millisecond.
    Alignment a = alignment;
    double t = refine_offset(rest, gt, offset, 0.02, 8, a, threshold, o.max_gap_s);
    t = refine_offset(rest, gt, t, 0.005, 20, a, threshold, o.max_gap_s);
    const TrimmedFit fit =
        trimmed_fit(associate_at(rest, gt, t, o.max_gap_s), o.inlier_floor_m, o.inlier_cap_m);
    if (!fit.ok) continue;
    const Eigen::AngleAxisd d(alignment.rotation.transpose() * fit.alignment.rotation);
    offsets.push_back(t - offset);  // small: a Unix-time offset's digits are not summed
    rotations.push_back(d.angle() * d.axis());
    translations.push_back(fit.alignment.translation);
  }
  CalibrationUncertainty u;
  if (offsets.size() < 2) return u;
  const auto squared = [](const Eigen::Vector3d& v) { return v.squaredNorm(); };
  u.clock_offset_s = spread(offsets, [](double x) { return x * x; });
  u.rotation_deg = spread(rotations, squared) * 180 / std::numbers::pi;
  u.translation_m = spread(translations, squared);
  return u;
}

}  // namespace uavtrack::detail
