// Every backend against the definition: exact backends must return exactly the in_ball() set
// (same points, same PointSum bits), approximate ones must stay within their stated error.
// The reference is a naive loop over the window written here, not the brute backend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {
namespace {

// ----------------------------------------------------------------------------------------------
// Data

struct Point {
  float x, y, z;
};

ScanBuffer scan_of(const std::vector<Point>& points) {
  ScanBuffer s;
  for (const Point& p : points) s.push_back({p.x, p.y, p.z});
  return s;
}

class Rng {
 public:
  explicit Rng(std::uint32_t seed) : gen_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(gen_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }

 private:
  std::mt19937 gen_;
};

/// A Horizon-like scan: a thin 60 x 10 deg band at 2-30 m, a few (0,0,0) no-returns, and
/// a 0.5 m target at `target` taking `target_points` of the returns.
ScanBuffer horizon_scan(Rng& rng, int points, const Point& target, int target_points) {
  std::vector<Point> out;
  constexpr float kDeg = 3.14159265f / 180;
  for (int i = 0; i < points; ++i) {
    if (i % 97 == 0) {
      out.push_back({0, 0, 0});
    } else if (i < target_points) {
      out.push_back({target.x + rng.uniform(-0.25f, 0.25f), target.y + rng.uniform(-0.25f, 0.25f),
                     target.z + rng.uniform(-0.1f, 0.1f)});
    } else {
      const float az = rng.uniform(-30, 30) * kDeg, el = rng.uniform(-5, 5) * kDeg;
      const float range = rng.uniform(2, 30);
      out.push_back({range * std::cos(el) * std::cos(az), range * std::cos(el) * std::sin(az),
                     range * std::sin(el)});
    }
  }
  return scan_of(out);
}

ScanBuffer random_scan(Rng& rng, int points, float extent) {
  std::vector<Point> out;
  for (int i = 0; i < points; ++i)
    out.push_back(
        {rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-extent, extent)});
  return scan_of(out);
}

/// The definition: the window's points (scan 0 = oldest) with in_ball(), in PointRef order.
struct Reference {
  std::deque<const ScanBuffer*> scans;

  std::vector<PointRef> points(const Eigen::Vector3f& c, float r) const {
    std::vector<PointRef> out;
    for (std::uint32_t k = 0; k < scans.size(); ++k)
      for (std::uint32_t i = 0; i < scans[k]->size(); ++i)
        if (in_ball(scans[k]->x[i], scans[k]->y[i], scans[k]->z[i], c.x(), c.y(), c.z(), r * r))
          out.push_back({k, i});
    return out;
  }
  PointSum sum(const Eigen::Vector3f& c, float r) const {
    PointSum s;
    for (const PointRef& p : points(c, r))
      s.add(scans[p.scan]->x[p.index], scans[p.scan]->y[p.index], scans[p.scan]->z[p.index]);
    return s;
  }
};

struct Query {
  Eigen::Vector3f centre;
  float radius;
};

// ----------------------------------------------------------------------------------------------
// The check

/// How far an approximate backend may move a point: leaf centre (octomap) or centroid
/// (pcl-voxelgrid) to any point of its leaf.
double reach_m(std::string_view backend, const SearchParams& p) {
  const nlohmann::json params = json_io::write(p);
  if (backend == "octomap")
    return std::sqrt(3.0) / 2 * params.at("octomap_resolution_m").get<double>();
  if (backend == "pcl-voxelgrid")
    return std::sqrt(3.0) * params.at("voxelgrid_leaf_m").get<double>();
  return 0;
}

class SearchBackend : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { search_ = make_search(GetParam(), params_); }

  void add(const ScanBuffer& scan) {
    search_->add_scan(scan.view());
    reference_.scans.push_back(&scan);
  }
  void evict() {
    search_->evict_oldest();
    reference_.scans.pop_front();
  }
  void clear() {
    search_->clear();
    reference_.scans.clear();
  }
  /// Pads the window with empty scans to whole blocks of voxel-hash (10 scans; it indexes a
  /// block once its 10 scans are in and loops over the scans still waiting): a corner case
  /// added in a scan or two then reaches its grid, not that loop. The other backends see empty
  /// scans.
  void whole_blocks() {
    constexpr std::size_t kVoxelHashBlockScans = 10;
    while (reference_.scans.size() % kVoxelHashBlockScans != 0) add(empty_);
  }

  /// Builds, then runs every query: exact backends must match the reference exactly,
  /// approximate ones must find every point within R - reach and none beyond R + reach.
  void check(const std::vector<Query>& queries) {
    search_->build();
    ASSERT_EQ(search_->window_scans(), reference_.scans.size());
    for (const Query& q : queries) {
      SCOPED_TRACE(testing::Message()
                   << "centre (" << q.centre.transpose() << "), radius " << q.radius);
      const PointSum got = search_->radius_sum(q.centre, q.radius);
      if (search_->exact()) {
        EXPECT_EQ(got, reference_.sum(q.centre, q.radius));
        EXPECT_EQ(search_->radius_points(q.centre, q.radius),
                  reference_.points(q.centre, q.radius));
        continue;
      }
      EXPECT_THROW(search_->radius_points(q.centre, q.radius), std::logic_error);
      if (std::isnan(q.radius)) {
        EXPECT_TRUE(got.empty());
        continue;
      }
      const double reach = reach_m(GetParam(), params_) + 1e-4;  // + float rounding of centres
      const double r = std::abs(q.radius);
      const std::uint64_t inner =
          r > reach ? reference_.sum(q.centre, static_cast<float>(r - reach)).count : 0;
      const std::uint64_t outer = reference_.sum(q.centre, static_cast<float>(r + reach)).count;
      EXPECT_GE(got.count, inner);
      EXPECT_LE(got.count, outer);
      ++approximate_queries_;
      // Reported, not asserted: the mean of a ball cut through a dense cloud moves with the
      // points gained or lost at the rim (TargetMeanErrorIsBounded asserts the tracker's case).
      const PointSum want = reference_.sum(q.centre, q.radius);
      if (!got.empty() && !want.empty())
        worst_mean_error_m_ = std::max(worst_mean_error_m_, (got.mean() - want.mean()).norm());
    }
  }

  void TearDown() override {
    if (approximate_queries_ > 0)
      std::printf("[ %s ] %d queries: counts within R -+ %.4f m; worst error of the mean %.4f m\n",
                  GetParam().c_str(), approximate_queries_, reach_m(GetParam(), params_),
                  worst_mean_error_m_);
  }

  SearchParams params_;
  const ScanBuffer empty_{};
  std::unique_ptr<NeighborSearch> search_;
  Reference reference_;
  int approximate_queries_ = 0;
  double worst_mean_error_m_ = 0;
};

std::vector<Query> queries_around(Rng& rng, const ScanBuffer& scan, int count, float radius) {
  std::vector<Query> out;
  for (int i = 0; i < count && scan.size() > 0; ++i) {
    const auto k = static_cast<std::size_t>(rng.integer(0, static_cast<int>(scan.size()) - 1));
    // On a point (distance 0 included), or near one.
    const float jitter = i % 3 == 0 ? 0.0f : radius;
    out.push_back(
        {{scan.x[k] + rng.uniform(-jitter, jitter), scan.y[k] + rng.uniform(-jitter, jitter),
          scan.z[k] + rng.uniform(-jitter, jitter)},
         radius});
  }
  return out;
}

// ----------------------------------------------------------------------------------------------
// Cases

TEST_P(SearchBackend, RandomClouds) {
  Rng rng(1);
  std::vector<ScanBuffer> scans;
  for (int k = 0; k < 4; ++k) scans.push_back(random_scan(rng, 400, 5.0f));
  for (const ScanBuffer& s : scans) add(s);
  for (const float radius : {0.3f, 1.0f, 2.5f}) check(queries_around(rng, scans[1], 15, radius));
}

TEST_P(SearchBackend, HorizonWindows) {
  Rng rng(2);
  std::vector<ScanBuffer> scans;
  const Point target{12.0f, 1.5f, 0.5f};
  for (int k = 0; k < 10; ++k) scans.push_back(horizon_scan(rng, 2400, target, 25));
  for (const ScanBuffer& s : scans) add(s);
  std::vector<Query> queries = queries_around(rng, scans[3], 20, 0.5f);
  queries.push_back({{target.x, target.y, target.z}, 0.5f});
  queries.push_back({{0, 0, 0}, 0.5f});  // the no-returns
  check(queries);
}

TEST_P(SearchBackend, PointsExactlyOnTheBoundary) {
  // A dyadic centre and radius 5 with 3-4-5 offsets: d2 == r2 == 25 exactly in float. Then the
  // last float inside and the first outside along each axis.
  const Point c{0.5f, 0.25f, -0.75f};
  const float r = 5.0f;
  std::vector<Point> points{{c.x + 3, c.y + 4, c.z},
                            {c.x, c.y - 3, c.z + 4},
                            {c.x - 4, c.y, c.z - 3},
                            {c.x + 5, c.y, c.z},
                            {c.x, c.y, c.z - 5},
                            {c.x + 3, std::nextafter(c.y + 4, 9.f), c.z},
                            {c.x - 3, std::nextafter(c.y - 4, 0.f), c.z}};
  for (int axis = 0; axis < 3; ++axis) {
    Point p = c;
    float* v = axis == 0 ? &p.x : axis == 1 ? &p.y : &p.z;
    const float start = *v;
    *v = start + 4.9f;
    while (in_ball(p.x, p.y, p.z, c.x, c.y, c.z, r * r)) *v = std::nextafter(*v, 100.f);
    points.push_back(p);  // first outside
    *v = std::nextafter(*v, -100.f);
    points.push_back(p);  // last inside
  }
  const ScanBuffer scan = scan_of(points);
  add(scan);
  whole_blocks();
  check({{{c.x, c.y, c.z}, r}, {{c.x, c.y, c.z}, std::nextafter(r, 0.f)}, {{c.x, c.y, c.z}, -r}});
}

TEST_P(SearchBackend, Duplicates) {
  std::vector<Point> points(300, Point{1.5f, -2.0f, 0.75f});
  points.resize(600, Point{1.75f, -2.0f, 0.75f});
  const ScanBuffer a = scan_of(points), b = scan_of(points);
  add(a);
  add(b);
  whole_blocks();
  check({{{1.5f, -2.0f, 0.75f}, 0.0f},
         {{1.5f, -2.0f, 0.75f}, 0.1f},
         {{1.6f, -2.0f, 0.75f}, 0.2f},
         {{1.6f, -2.0f, 0.75f}, 1.0f}});
}

TEST_P(SearchBackend, EmptyWindowsAndScans) {
  const std::vector<Query> queries{{{0, 0, 0}, 1.0f}, {{1, 2, 3}, 100.0f}, {{0, 0, 0}, 0.0f}};
  check(queries);  // nothing added
  const ScanBuffer empty, zeros = scan_of(std::vector<Point>(50, Point{0, 0, 0}));
  add(empty);
  check(queries);
  add(zeros);
  add(empty);
  whole_blocks();
  check(queries);
  evict();
  evict();
  check(queries);  // the zeros left: a block of empty scans and a stale point
  while (!reference_.scans.empty()) evict();
  check(queries);  // empty again after evictions
  EXPECT_THROW(search_->evict_oldest(), std::logic_error);
}

TEST_P(SearchBackend, FarCentresTinyAndHugeRadii) {
  Rng rng(3);
  const ScanBuffer scan = horizon_scan(rng, 2400, {8, 0, 0}, 40);
  add(scan);
  whole_blocks();
  check({{{5000, -5000, 9000}, 0.5f},
         {{-9999, 0, 0}, 1000.0f},
         {{8, 0, 0}, 1e-6f},
         {{scan.x[5], scan.y[5], scan.z[5]}, 0.0f},
         {{8, 0, 0}, 1e6f},
         {{8, 0, 0}, 1e30f},  // r * r overflows to inf: everything matches
         {{8, 0, 0}, std::numeric_limits<float>::quiet_NaN()}});
}

TEST_P(SearchBackend, TumblingSequence) {
  Rng rng(4);
  std::vector<ScanBuffer> pool;
  for (int k = 0; k < 12; ++k) pool.push_back(horizon_scan(rng, 300, {6, 1, 0}, 30));
  for (int frame = 0; frame + 3 <= 12; frame += 3) {
    clear();
    for (int k = frame; k < frame + 3; ++k) add(pool[k]);
    check(queries_around(rng, pool[frame], 6, 0.5f));
  }
}

TEST_P(SearchBackend, SlidingSequence) {
  Rng rng(5);
  std::vector<ScanBuffer> pool;
  for (int k = 0; k < 40; ++k) {
    ScanBuffer s = horizon_scan(rng, 200 + 37 * (k % 5), {6, 1, 0}, 40);
    if (k % 7 == 3) s.clear();  // an empty scan now and then
    pool.push_back(std::move(s));
  }
  for (int k = 0; k < 5; ++k) add(pool[k]);
  for (int k = 5; k < 40; ++k) {
    add(pool[k]);
    evict();
    const ScanBuffer& some = pool[k - 2].size() > 0 ? pool[k - 2] : pool[k - 1];
    std::vector<Query> queries = queries_around(rng, some, 4, 0.5f);
    queries.push_back({{6, 1, 0}, 0.5f});
    check(queries);
  }
}

// Long enough for backends that index scans in blocks (voxel-hash: 10 scans) to build several,
// evict scans from the oldest one by one, and shrink and regrow the window; scans of a few points
// give tables of a few buckets, so the rows of cells a query reaches wrap round and collide.
TEST_P(SearchBackend, LongSlidingWindow) {
  Rng rng(7);
  std::vector<ScanBuffer> pool;
  for (int k = 0; k < 90; ++k) {
    const int size = k % 9 == 4 ? 0 : k % 4 == 1 ? 3 + k % 5 : 150 + 29 * (k % 6);
    pool.push_back(horizon_scan(rng, size, {6, 1, 0}, 20));
  }
  std::size_t next = 0;
  const auto slide = [&](int window) {
    while (reference_.scans.size() > static_cast<std::size_t>(window)) evict();
    add(pool[next++]);
    if (reference_.scans.size() > static_cast<std::size_t>(window)) evict();
    const ScanBuffer& some = *reference_.scans[reference_.scans.size() / 2];
    std::vector<Query> queries = queries_around(rng, some.size() > 0 ? some : pool[0], 3, 0.5f);
    queries.push_back({{6, 1, 0}, 0.5f});
    queries.push_back({{6, 1, 0}, 2.5f});
    queries.push_back({{6, 1, 0}, 1e6f});  // the box of every cell: every point a candidate
    check(queries);
  };
  for (int frame = 0; frame < 50; ++frame) slide(23);
  for (int frame = 0; frame < 15; ++frame) slide(4);  // shrink: whole blocks leave
  for (int frame = 0; frame < 25; ++frame) slide(17);
}

/// The tracker's case: a compact target with clear space around it. Exact backends give the
/// exact mean; octomap moves it by at most sqrt(3)/2 * resolution; pcl-voxelgrid (centroids
/// weighted by their points) keeps it up to float rounding.
TEST_P(SearchBackend, TargetMeanErrorIsBounded) {
  Rng rng(6);
  const Point target{9.0f, -1.0f, 0.6f};
  std::vector<Point> points;
  for (int i = 0; i < 300; ++i)
    points.push_back({target.x + rng.uniform(-0.2f, 0.2f), target.y + rng.uniform(-0.2f, 0.2f),
                      target.z + rng.uniform(-0.1f, 0.1f)});
  for (int i = 0; i < 2000; ++i)  // a wall 3 m behind the target and ground 2 m below
    points.push_back(i % 2 ? Point{12.0f, rng.uniform(-5, 5), rng.uniform(-2, 3)}
                           : Point{rng.uniform(2, 20), rng.uniform(-5, 5), -1.4f});
  const ScanBuffer scan = scan_of(points);
  add(scan);
  whole_blocks();
  search_->build();
  const double bound = GetParam() == "octomap" ? reach_m(GetParam(), params_) : 1e-4;
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3f c(target.x + rng.uniform(-0.1f, 0.1f),
                            target.y + rng.uniform(-0.1f, 0.1f),
                            target.z + rng.uniform(-0.1f, 0.1f));
    const PointSum got = search_->radius_sum(c, 0.6f);
    const PointSum want = reference_.sum(c, 0.6f);
    ASSERT_EQ(want.count, 300u);
    ASSERT_FALSE(got.empty());
    const double error = (got.mean() - want.mean()).norm();
    worst = std::max(worst, error);
    if (search_->exact()) {
      EXPECT_EQ(got, want);
    }
    EXPECT_LE(error, bound);
  }
  std::printf("[ %s ] target mean error: worst %.6f m (bound %.6f m)\n", GetParam().c_str(), worst,
              search_->exact() ? 0.0 : bound);
  RecordProperty("worst_mean_error_m", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(AllBackends, SearchBackend, testing::ValuesIn(search_backend_names()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// ----------------------------------------------------------------------------------------------
// The registry

TEST(SearchRegistry, NamesInOrderAndExactness) {
  const std::vector<std::string> want{"brute",   "pcl-kdtree", "nanoflann",    "pcl-octree",
                                      "octomap", "voxel-hash", "pcl-voxelgrid"};
  ASSERT_EQ(search_backend_names(), want);
  EXPECT_EQ(want.front(), kReferenceBackend);
  for (const std::string& name : want) {
    const auto search = make_search(name);
    EXPECT_EQ(search->name(), name);
    EXPECT_EQ(search->exact(), name != "octomap" && name != "pcl-voxelgrid") << name;
    EXPECT_EQ(search_backend(name).exact, search->exact()) << name;  // the entry says the same
    EXPECT_GT(search->memory_bytes(), 0u);
  }
}

TEST(SearchRegistry, RejectsUnknownNames) {
  try {
    make_search("kd-tree");
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("kd-tree"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("voxel-hash"), std::string::npos);  // lists known names
  }
  EXPECT_EQ(find_search_backend("kd-tree"), nullptr);
  EXPECT_EQ(find_search_backend("octomap"), &search_backend("octomap"));
}

// ----------------------------------------------------------------------------------------------
// The parameters: each backend's own, side by side in one object

std::string read_error(const char* text) {
  SearchParams p;
  try {
    json_io::read(nlohmann::json::parse(text), "config.json", p, "search");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SearchParams, EveryBackendsKeysWithTheirDefaults) {
  EXPECT_EQ(json_io::write(SearchParams{}), nlohmann::json::parse(R"({
      "kdtree_leaf_size": 10, "octree_resolution_m": 0.1, "octomap_resolution_m": 0.1,
      "voxel_cell_m": 1.0, "voxelgrid_leaf_m": 0.05})"));
}

TEST(SearchParams, ReadsCopiesAndHandsEachBackendItsOwn) {
  SearchParams p;
  json_io::read(nlohmann::json::parse(R"({"voxel_cell_m": 0.5, "kdtree_leaf_size": 4})"), "c", p);
  const SearchParams copy = p;
  p = {};
  const nlohmann::json j = json_io::write(copy);
  EXPECT_EQ(j.at("voxel_cell_m"), 0.5);
  EXPECT_EQ(j.at("kdtree_leaf_size"), 4);
  EXPECT_EQ(j.at("octomap_resolution_m"), 0.1);
  EXPECT_EQ(json_io::write(p).at("voxel_cell_m"), 1.0);  // the copy is deep
  for (const std::string& name : search_backend_names())
    EXPECT_EQ(make_search(name, copy)->name(), name);
}

TEST(SearchParams, BadValuesAndUnknownKeysNameTheirKey) {
  EXPECT_EQ(read_error(R"({"voxel_cell_m": 0.0})")
                .rfind("config.json: search.voxel_cell_m: must be positive", 0),
            0u);
  EXPECT_NE(read_error(R"({"octomap_resolution_m": -1})").find("search.octomap_resolution_m"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"octree_resolution_m": "fine"})").find("search.octree_resolution_m"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"voxelgrid_leaf_m": 0})").find("search.voxelgrid_leaf_m"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"kdtree_leaf_size": 0})").find("search.kdtree_leaf_size"),
            std::string::npos);
  EXPECT_EQ(read_error(R"({"kdtree_leaf": 8})"), "config.json: search.kdtree_leaf: unknown key");
}

}  // namespace
}  // namespace uavtrack
