// Target detection in a window (see detector.hpp): bin the foreground returns into cells, join
// 26-connected cells into clusters, keep the clusters the size of the target.
#include "uavtrack/track/detector.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace uavtrack {
namespace {

struct Cell {
  std::size_t first_point = 0;  // into the foreground list, chained through `next`
  int cluster = -1;
  Eigen::Vector3i index = Eigen::Vector3i::Zero();
};

using CellIndex = Eigen::Vector3i;

std::int64_t cell_key(const CellIndex& c) {
  auto axis = [](int v) { return static_cast<std::int64_t>(v + (1 << 20)) & ((1 << 21) - 1); };
  return axis(c.x()) | (axis(c.y()) << 21) | (axis(c.z()) << 42);
}

}  // namespace

std::vector<Candidate> detect_targets(std::span<const ScanView> window,
                                      const BackgroundModel* background, const DetectorOptions& o) {
  const double inv_cell = 1.0 / o.cell_m;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> times;
  std::unordered_map<std::int64_t, Cell> cells;
  std::vector<std::size_t> next;  // per point: the next point of its cell, or npos
  constexpr std::size_t npos = ~std::size_t{0};

  for (const ScanView& scan : window) {
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const Eigen::Vector3d p(scan.x[i], scan.y[i], scan.z[i]);
      if ((p - o.centre).norm() > o.region_m) continue;
      if (background != nullptr && background->is_scene(scan.x[i], scan.y[i], scan.z[i])) continue;
      const CellIndex c = (p * inv_cell).array().floor().cast<int>();
      auto [it, inserted] = cells.try_emplace(cell_key(c));
      Cell& cell = it->second;
      cell.index = c;
      next.push_back(inserted ? npos : cell.first_point);
      cell.first_point = points.size();
      points.push_back(p);
      times.push_back(scan.point_time_s(i));
    }
  }

  std::vector<Candidate> out;
  std::vector<std::int64_t> stack;
  int clusters = 0;
  for (auto& [key, seed] : cells) {
    if (seed.cluster >= 0) continue;
    Candidate cand;
    std::vector<std::size_t> members;
    seed.cluster = clusters;
    stack.assign(1, key);
    while (!stack.empty()) {
      const std::int64_t k = stack.back();
      stack.pop_back();
      const Cell& cell = cells.at(k);
      for (std::size_t p = cell.first_point; p != npos; p = next[p]) members.push_back(p);
      const CellIndex& c = cell.index;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find(cell_key(c + CellIndex(dx, dy, dz)));
            if (it == cells.end() || it->second.cluster >= 0) continue;
            it->second.cluster = clusters;
            stack.push_back(it->first);
          }
    }
    ++clusters;
    if (members.size() < o.min_points) continue;
    std::sort(members.begin(), members.end());  // sums in point order: the same bits every run
    double time_sum = 0;
    for (const std::size_t m : members) {
      cand.centroid += points[m];
      time_sum += times[m];
    }
    cand.points = members.size();
    cand.centroid /= static_cast<double>(cand.points);
    cand.mean_time_s = time_sum / static_cast<double>(cand.points);
    for (const std::size_t m : members)
      cand.radius_m = std::max(cand.radius_m, (points[m] - cand.centroid).norm());
    // Noise and the window's smear widen a cluster a little beyond the target's own size.
    if (cand.radius_m <= o.target_radius_m * 1.5 + 0.1) out.push_back(cand);
  }
  // Distance first, then size and position: a deterministic order whatever the hash order.
  std::sort(out.begin(), out.end(), [&](const Candidate& a, const Candidate& b) {
    const double da = (a.centroid - o.centre).norm(), db = (b.centroid - o.centre).norm();
    if (da != db) return da < db;
    if (a.points != b.points) return a.points > b.points;
    return std::lexicographical_compare(a.centroid.data(), a.centroid.data() + 3, b.centroid.data(),
                                        b.centroid.data() + 3);
  });
  return out;
}

}  // namespace uavtrack
