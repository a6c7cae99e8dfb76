// first_moving_target() (calibration_steps.hpp): the robust tracker's own acquisition without a
// start position takes the foreground cluster with most returns after 1 s of scene learning,
// which on the simulated hall and open field is a piece of clutter it then holds for the whole
// flight. Calibration can afford to look at the whole recording first: what is static over it is
// scene, and the UAV is the foreground that moves.
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "calibration_steps.hpp"
#include "uavtrack/track/detector.hpp"

namespace uavtrack::detail {
namespace {

constexpr double kVoxelM = 0.2;
constexpr double kBinS = 2.0;             // a static voxel is hit in most bins of this length
constexpr double kStaticShare = 0.4;      // of the recording's bins
constexpr std::size_t kWindowScans = 10;  // detection windows
constexpr std::size_t kRun = 5;           // windows in a row seeing the same moving cluster
constexpr double kMaxStepM = 1.0;         // between consecutive windows (10 m/s at 0.1 s)
constexpr std::size_t kSceneEvery = 4;    // every 4th return builds the scene map

std::uint64_t voxel(float x, float y, float z) {
  const auto cell = [](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / kVoxelM)) +
                                      (1 << 20)) &
           0x1FFFFF;
  };
  return cell(x) << 42 | cell(y) << 21 | cell(z);
}

std::unordered_set<std::uint64_t> static_scene(std::span<const ScanView> scans) {
  struct Hits {
    long last_bin = -1;
    int bins = 0;
  };
  std::unordered_map<std::uint64_t, Hits> hits;
  const double t0 = scans.front().start_s();
  std::size_t seen = 0;
  for (const ScanView& s : scans) {
    const long bin = static_cast<long>((s.start_s() - t0) / kBinS);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (++seen % kSceneEvery) continue;
      Hits& h = hits[voxel(s.x[i], s.y[i], s.z[i])];
      if (h.last_bin != bin) h.last_bin = bin, ++h.bins;
    }
  }
  const double bins = std::ceil((scans.back().start_s() - t0 + 1e-9) / kBinS);
  const int needed = std::max(2, static_cast<int>(std::ceil(kStaticShare * bins)));
  std::unordered_set<std::uint64_t> scene;
  constexpr std::uint64_t kOne = 1;
  for (const auto& [key, h] : hits) {
    if (h.bins < needed) continue;
    // With its 26 neighbours: a surface's range noise spills into them.
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          scene.insert(key + static_cast<std::uint64_t>(dx) * (kOne << 42) +
                       static_cast<std::uint64_t>(dy) * (kOne << 21) +
                       static_cast<std::uint64_t>(dz));
  }
  return scene;
}

}  // namespace

std::optional<TrackSample> first_moving_target(std::span<const ScanView> scans,
                                               double target_radius_m) {
  if (scans.size() < kWindowScans * kRun) return std::nullopt;
  const std::unordered_set<std::uint64_t> scene = static_scene(scans);
  DetectorOptions options;
  options.target_radius_m = target_radius_m;
  options.min_points = 3;
  std::vector<std::optional<Candidate>> best;  // per window
  std::vector<ScanBuffer> foreground(kWindowScans);
  std::vector<ScanView> views(kWindowScans);
  for (std::size_t w = 0; w + kWindowScans <= scans.size(); w += kWindowScans) {
    for (std::size_t k = 0; k < kWindowScans; ++k) {
      const ScanView& s = scans[w + k];
      ScanBuffer& f = foreground[k];
      f = ScanBuffer{};
      f.start_ns = s.start_ns;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (!scene.contains(voxel(s.x[i], s.y[i], s.z[i]))) f.push_back(s.point(i));
      views[k] = f.view();
    }
    std::optional<Candidate> most;
    for (const Candidate& c : detect_targets(views, nullptr, options))
      if (!most || c.points > most->points) most = c;
    best.push_back(most);
    if (best.size() < kRun) continue;
    const std::size_t first = best.size() - kRun;
    bool coherent = true;
    for (std::size_t k = first; k < best.size() && coherent; ++k)
      coherent = best[k] && (k == first || (best[k]->centroid - best[k - 1]->centroid).norm() <
                                               kMaxStepM);
    if (coherent && (best.back()->centroid - best[first]->centroid).norm() > 0.05)
      return TrackSample{best[first]->mean_time_s, best[first]->centroid};
  }
  return std::nullopt;
}

}  // namespace uavtrack::detail
