// Every backend's fast path (SearchBackendEntry::make_fast) against the backend itself: the
// same radius_sum() bits over many random windows, tumbling and sliding, and every corner case
// a query can hit. The windows are built so that the backends' approximations matter: dense
// clusters put many points in each octomap leaf and VoxelGrid leaf (where VoxelGrid's float
// centroid depends on the order it sums them in), scattered points and far outliers stretch
// the bounding box, and the queries sit on, beside and far from the clusters.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {
namespace {

// Random numbers as the other search tests draw them, from one mt19937 per test.
struct WindowRng : std::mt19937 {
  using std::mt19937::mt19937;
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(*this); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*this); }
};

Eigen::Vector3f random_point(WindowRng& rng, float extent) {
  return {rng.uniform(-extent, extent), rng.uniform(-extent, extent),
          rng.uniform(-extent, extent)};
}

/// A scan: a dense cluster (a target) at `target`, points scattered over a field, and once in a
/// while a far outlier or an exact duplicate.
ScanBuffer random_scan(WindowRng& rng, const Eigen::Vector3f& target) {
  ScanBuffer s;
  const int cluster = rng.integer(0, 300), scattered = rng.integer(0, 300);
  const float spread = rng.uniform(0.02f, 0.4f);
  for (int i = 0; i < cluster; ++i) {
    const Eigen::Vector3f p = target + random_point(rng, spread);
    s.push_back({p.x(), p.y(), p.z()});
  }
  for (int i = 0; i < scattered; ++i) {
    const Eigen::Vector3f p = random_point(rng, 30);
    s.push_back({p.x(), p.y(), p.z()});
  }
  if (rng.integer(0, 9) == 0) s.push_back({rng.uniform(-900, 900), 5, -3});
  if (s.size() > 0 && rng.integer(0, 3) == 0) s.push_back(s.view().point(0));
  return s;
}

/// Queries around the target, exactly on a point, far away, and the corner cases.
std::vector<std::pair<Eigen::Vector3f, float>> queries(WindowRng& rng, const Eigen::Vector3f& target,
                                                        const ScanBuffer& newest) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<std::pair<Eigen::Vector3f, float>> q;
  for (int i = 0; i < 6; ++i)
    q.emplace_back(target + random_point(rng, 0.3f), rng.uniform(0.05f, 1.0f));
  if (newest.size() > 0) {
    const PointRecord p = newest.view().point(newest.size() - 1);
    q.emplace_back(Eigen::Vector3f(p.x, p.y, p.z), 0.0f);
  }
  q.emplace_back(random_point(rng, 30), rng.uniform(0.1f, 3.0f));
  q.emplace_back(Eigen::Vector3f(500, 500, 500), 1.0f);
  q.emplace_back(target, -0.5f);
  q.emplace_back(target, 1e-6f);
  q.emplace_back(target, 1e20f);  // r * r overflows: everything matches
  q.emplace_back(target, std::numeric_limits<float>::quiet_NaN());
  q.emplace_back(Eigen::Vector3f(kInf, 0, 0), kInf);
  q.emplace_back(Eigen::Vector3f(std::nanf(""), 0, 0), 1.0f);
  return q;
}

struct Case {
  std::string backend;
  nlohmann::json params;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.backend + "_" + std::to_string(info.index);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class FastPath : public testing::TestWithParam<Case> {
 protected:
  SearchParams params() const {
    SearchParams p;
    json_io::read(GetParam().params, "test", p);
    return p;
  }
};

// Many random windows, each frame compared query by query, bit for bit. Sliding windows change
// length too (several scans in, several out), so both structures see every kind of update.
TEST_P(FastPath, SameSumsAsTheBackendOverRandomWindows) {
  const SearchParams p = params();
  const auto backend = make_search(GetParam().backend, p);
  const auto fast = make_search(GetParam().backend, p, SearchPath::fast);
  ASSERT_TRUE(search_backend(GetParam().backend).make_fast);
  EXPECT_EQ(fast->name(), backend->name());
  WindowRng rng(7);
  std::vector<ScanBuffer> scans;
  std::size_t compared = 0, nonempty = 0;
  for (int frame = 0; frame < 120; ++frame) {
    const Eigen::Vector3f target(10 + 0.02f * frame, -2 + 0.01f * frame, 1.5f);
    const bool tumbling = frame % 15 == 0;
    if (tumbling) {
      scans.clear();
      backend->clear();
      fast->clear();
    }
    const int in = tumbling ? rng.integer(0, 8) : rng.integer(1, 2);
    for (int k = 0; k < in; ++k) scans.push_back(random_scan(rng, target));
    // ScanBuffers move in the vector: views are re-added after every change, oldest first.
    backend->clear();
    fast->clear();
    const int out = tumbling ? 0 : std::min<int>(rng.integer(0, 2), scans.size() > 6 ? 2 : 0);
    scans.erase(scans.begin(), scans.begin() + out);
    for (const ScanBuffer& s : scans) {
      backend->add_scan(s.view());
      fast->add_scan(s.view());
    }
    backend->build();
    fast->build();
    const ScanBuffer empty;
    for (const auto& [c, r] : queries(rng, target, scans.empty() ? empty : scans.back())) {
      const PointSum want = backend->radius_sum(c, r), got = fast->radius_sum(c, r);
      ASSERT_EQ(got, want) << "frame " << frame << ", centre (" << c.transpose() << "), r " << r;
      ++compared;
      nonempty += !want.empty();
    }
  }
  EXPECT_GT(nonempty, compared / 3);  // many queries find something to disagree on
}

// The incremental updates themselves (add the newest, evict the oldest), not only reloads.
TEST_P(FastPath, SameSumsThroughSlidingUpdates) {
  const SearchParams p = params();
  const auto backend = make_search(GetParam().backend, p);
  const auto fast = make_search(GetParam().backend, p, SearchPath::fast);
  WindowRng rng(11);
  std::vector<ScanBuffer> scans(60);
  for (std::size_t k = 0; k < scans.size(); ++k)
    scans[k] = random_scan(rng, Eigen::Vector3f(5 + 0.05f * k, 0, 0));
  constexpr std::size_t kWindow = 8;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    backend->add_scan(scans[k].view());
    fast->add_scan(scans[k].view());
    if (k >= kWindow) {
      backend->evict_oldest();
      fast->evict_oldest();
    }
    backend->build();
    fast->build();
    const Eigen::Vector3f target(5 + 0.05f * k, 0, 0);
    for (const auto& [c, r] : queries(rng, target, scans[k]))
      ASSERT_EQ(fast->radius_sum(c, r), backend->radius_sum(c, r)) << "scan " << k;
  }
}

// An empty window and empty scans answer nothing on either path.
TEST_P(FastPath, EmptyWindows) {
  const SearchParams p = params();
  const auto fast = make_search(GetParam().backend, p, SearchPath::fast);
  fast->build();
  EXPECT_TRUE(fast->radius_sum(Eigen::Vector3f::Zero(), 1e20f).empty());
  const ScanBuffer empty;
  fast->add_scan(empty.view());
  fast->build();
  EXPECT_TRUE(fast->radius_sum(Eigen::Vector3f::Zero(), 1e20f).empty());
  EXPECT_EQ(fast->window_scans(), 1u);
  EXPECT_THROW(fast->radius_points(Eigen::Vector3f::Zero(), 1), std::logic_error);
}

INSTANTIATE_TEST_SUITE_P(
    Backends, FastPath,
    testing::Values(Case{"octomap", nlohmann::json::object()},
                    Case{"octomap", {{"octomap_resolution_m", 0.37}}},
                    Case{"pcl-voxelgrid", nlohmann::json::object()},
                    Case{"pcl-voxelgrid", {{"voxelgrid_leaf_m", 0.013}}},
                    // So small a leaf over a 1.8 km box: the leaf VoxelGrid would overflow on
                    // is enlarged (voxelgrid_leaf), on both paths alike.
                    Case{"pcl-voxelgrid", {{"voxelgrid_leaf_m", 1e-4}}}),
    case_name);

// Only the approximate backends have one; the exact ones are shared with brute force instead.
TEST(FastPaths, OnlyTheApproximateBackendsHaveOne) {
  for (const SearchBackendEntry* b : search_backends())
    EXPECT_EQ(b->make_fast != nullptr, !b->exact) << b->name;
  // Without one, SearchPath::fast builds the backend itself.
  EXPECT_EQ(make_search("brute", {}, SearchPath::fast)->name(), "brute");
}

}  // namespace
}  // namespace uavtrack
