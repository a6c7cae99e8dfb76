// evo's APE w.r.t. the translation part: associate, optionally align (est.align(ref,
// correct_scale, only_scale = correct_scale and not align)), then per-pose position errors and
// evo's statistics (numpy: median of the two middle values for even counts, population std).
#include "uavtrack/eval/ape.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "uavtrack/core/stats.hpp"

namespace uavtrack {
namespace {

void fill_statistics(ApeStats& s) {
  const ScratchVector<double>& e = s.errors;
  const auto n = static_cast<double>(e.size());
  s.matched = e.size();
  s.sse = std::accumulate(e.begin(), e.end(), 0.0, [](double a, double v) { return a + v * v; });
  s.mean = std::accumulate(e.begin(), e.end(), 0.0) / n;
  s.rmse = std::sqrt(s.sse / n);
  double squares = 0;
  for (const double v : e) squares += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(squares / n);
  const auto [min, max] = std::minmax_element(e.begin(), e.end());
  s.min = *min;
  s.max = *max;
  ScratchVector<double> reordered = e;  // median_in_place reorders
  s.median = median_in_place(reordered);
}

}  // namespace

ApeStats ape(const Trajectory& ref, const Trajectory& est, const ApeOptions& options) {
  ApeStats s;
  s.association = associate(ref, est, options.t_max_diff);
  if (s.association.ref_index.empty())
    throw std::invalid_argument("APE: no matching timestamps between the reference (" +
                                std::to_string(ref.size()) + " poses) and the estimate (" +
                                std::to_string(est.size()) + " poses) with max. time diff " +
                                std::to_string(options.t_max_diff) + " s");
  const std::size_t n = s.association.ref_index.size();
  ScratchVector<Eigen::Vector3d> r(n), e(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = ref.positions[s.association.ref_index[i]];
    e[i] = est.positions[s.association.est_index[i]];
  }
  if (options.align || options.correct_scale) {
    s.alignment = umeyama(e, r, options.correct_scale);
    if (!options.align) {  // scale only
      s.alignment.rotation.setIdentity();
      s.alignment.translation.setZero();
    }
    for (Eigen::Vector3d& p : e)
      p = s.alignment.rotation * (s.alignment.scale * p) + s.alignment.translation;
  }
  s.errors.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.errors[i] = (r[i] - e[i]).norm();
  fill_statistics(s);
  return s;
}

}  // namespace uavtrack
