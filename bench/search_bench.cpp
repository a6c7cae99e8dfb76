// Neighbour-search backends per frame, as the tracker uses them:
//   Search/<backend>/<tumbling|sliding>/N:<n>/Q:<queries>
// one iteration = one frame: update the window (tumbling: clear + N scans; sliding: add the
// newest scan, evict the oldest), build(), then Q radius queries (R = 0.5 m) around the target.
// Counters: build_us, query_us, total_us (per frame, this thread's CPU time), mem_bytes (the
// backend's own estimate), heap_bytes (live heap growth measured with mallinfo2, PCL's and
// OctoMap's internals included), window_points (mean per frame), and Gpts_per_s (window points
// x queries / query time, over every frame; brute's throughput), ns_per_new_point (total over
// the points that entered the window: the newest scan's when sliding) and clock_us (what reading
// the clock costs, already taken off every interval).
//   Search/floor/hash-one-scan
// the cost of hashing one scan's points into buckets, the floor a sliding frame is read against.
//   Track/<backend>/<tumbling|sliding>/N:<n>
// the whole tracker (KF) over a 1 s stream: frame_us per frame (CPU time); integrate_us and
// search_us as the tracker reports them (wall time).
// (No MinTime/Iterations here: they would append "/min_time:..." to the names. Pass
// --benchmark_min_time=0.1: the whole set then takes about four minutes of CPU.)
//
// Windows come from the default simulator recording datasets/generated/open-field-paper when
// it exists (its returns: no-return shots dropped, as the tracker integrates them), else from
// synthetic Horizon-density scans: 2,400 points per 10 ms in a thin 60 x 10 deg band at 2-30 m,
// with a 0.5 m target at ~10 m taking ~20 of them. Every benchmark's label names which: the
// recording id (name + content hash, as the sweep keys results) or "synthetic ...", and
// `make perf` keeps it per benchmark so times are only compared on the same data.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <numeric>
#include <optional>
#include <random>
#include <string>

#include "kernel.hpp"  // src/search: the voxel-hash kernel, for the floor
#include "uavtrack/engine/plan.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/search/neighbor_search.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

/// This thread's CPU time: the per-part counters stay meaningful on a shared, loaded machine.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// What one timed interval carries of the clock itself: reading this thread's CPU time is a
/// system call (1.6 us on the 2-core VM), as long as a sliding voxel-hash frame's update. The
/// least of many back-to-back readings, so never more than the clock really adds; the
/// per-frame counters subtract it once per interval they time.
double clock_overhead_s() {
  static const double overhead = [] {
    double least = 1;
    for (int k = 0; k < 200; ++k) {
      const double t0 = cpu_seconds();
      least = std::min(least, cpu_seconds() - t0);
    }
    return least;
  }();
  return overhead;
}

struct Stream {
  std::string source;
  std::vector<ScanBuffer> owned;  // synthetic scans
  std::optional<Recording> recording;
  std::optional<ReturnScans> returns;
  std::vector<ScanView> scans;
  std::vector<Eigen::Vector3f> target;  // per scan, sensor frame
};

Eigen::Vector3f synthetic_target(double t) {
  return {10.0f + 1.5f * static_cast<float>(std::sin(0.7 * t)),
          -1.0f + 2.0f * static_cast<float>(t), 0.5f};
}

void synthesise(Stream& s, int scans) {
  constexpr float kDeg = 3.14159265f / 180;
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(0, 1);
  for (int k = 0; k < scans; ++k) {
    ScanBuffer& scan = s.owned.emplace_back();
    scan.start_ns = 1'000'000'000 + std::int64_t{k} * 10'000'000;
    const Eigen::Vector3f t = synthetic_target(k * 0.01);
    s.target.push_back(t);
    for (int i = 0; i < 2400; ++i) {
      const auto offset = static_cast<std::uint32_t>(i * 4167);
      if (i % 120 == 7) {  // ~20 target returns: points on a 0.25 m sphere around the centre
        Eigen::Vector3f d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
        const Eigen::Vector3f p = t + 0.25f * d.normalized();
        scan.push_back({p.x(), p.y(), p.z(), 100, 0, static_cast<std::uint8_t>(i % 6), offset});
        continue;
      }
      const float az = (60 * u(rng) - 30) * kDeg, el = (10 * u(rng) - 5) * kDeg;
      const float range = 2 + 28 * u(rng);
      scan.push_back({range * std::cos(el) * std::cos(az), range * std::cos(el) * std::sin(az),
                      range * std::sin(el), 50, 0, static_cast<std::uint8_t>(i % 6), offset});
    }
  }
  for (const ScanBuffer& b : s.owned) s.scans.push_back(b.view());
  s.source = "synthetic Horizon-density scans (" + std::to_string(scans) + ", seed 42)";
}

const Stream& stream() {
  static const Stream s = [] {
    Stream s;
    const auto dir =
        std::filesystem::path(UAVTRACK_SOURCE_DIR) / "datasets" / "generated" / "open-field-paper";
    if (std::filesystem::exists(dir / "recording.json")) {
      try {
        s.recording = Recording::open(dir, Verify::lazy);
        // Without no-return shots, as the tracker integrates them (see ReturnScans).
        s.returns.emplace(s.recording->scans());
        s.scans.assign(s.returns->scans().begin(), s.returns->scans().end());
        const RecordingMeta& meta = s.recording->meta();
        const Eigen::Matrix4d world_to_sensor = meta.sensor_to_world.inverse();
        const Trajectory& gt = s.recording->ground_truth();
        for (const ScanView& scan : s.scans) {
          Eigen::Vector3d p = meta.initial_position_world;
          if (!gt.stamps.empty()) {  // the ground-truth sample nearest the scan (10 ms apart)
            const auto it = std::lower_bound(gt.stamps.begin(), gt.stamps.end(), scan.start_s());
            p = gt.positions[std::min<std::size_t>(it - gt.stamps.begin(), gt.stamps.size() - 1)];
          }
          s.target.push_back((world_to_sensor * p.homogeneous()).head<3>().cast<float>());
        }
        s.source = engine::content_id(*s.recording) + " (returns only)";
      } catch (const std::exception& e) {
        std::fprintf(stderr, "search_bench: %s; using synthetic scans\n", e.what());
        s = Stream{};
      }
    }
    if (s.scans.size() < 200) {
      s = Stream{};
      synthesise(s, 300);
    }
    return s;
  }();
  return s;
}

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

void bench_search(benchmark::State& state, const std::string& backend, bool sliding, int n,
                  int queries) {
  const Stream& s = stream();
  const std::size_t pool = s.scans.size();
  const std::size_t heap_before = heap_in_use();
  auto search = make_search(backend);
  std::size_t next = 0;  // the next scan to enter the window
  if (sliding) {
    for (int k = 0; k < n; ++k) search->add_scan(s.scans[next++ % pool]);
    search->build();
  }
  double build_s = 0, query_s = 0;
  std::uint64_t found = 0, window_points = 0, new_points = 0;  // summed over the frames
  for (auto _ : state) {
    const double t0 = cpu_seconds();
    if (sliding) {
      search->add_scan(s.scans[next++ % pool]);
      search->evict_oldest();
    } else {
      search->clear();
      for (int k = 0; k < n; ++k) search->add_scan(s.scans[next++ % pool]);
    }
    search->build();
    const double t1 = cpu_seconds();
    const Eigen::Vector3f target = s.target[(next - 1) % pool];
    for (int q = 0; q < queries; ++q) {
      // The prediction is never quite on the target: spread the centres a few cm around it.
      const float a = 0.7f * static_cast<float>(q);
      const PointSum sum =
          search->radius_sum(target + 0.05f * Eigen::Vector3f(std::cos(a), std::sin(a), 0), 0.5f);
      found += sum.count;
      benchmark::DoNotOptimize(sum);
    }
    const double t2 = cpu_seconds();
    build_s += t1 - t0 - clock_overhead_s();
    query_s += t2 - t1 - clock_overhead_s();
    for (std::size_t k = next - static_cast<std::size_t>(n); k < next; ++k)
      window_points += s.scans[k % pool].size();
    new_points += sliding ? s.scans[(next - 1) % pool].size() : 0;
  }
  const double frames = static_cast<double>(state.iterations());
  if (!sliding) new_points = window_points;
  state.counters["build_us"] = 1e6 * build_s / frames;
  state.counters["query_us"] = 1e6 * query_s / frames;
  state.counters["total_us"] = 1e6 * (build_s + query_s) / frames;
  state.counters["clock_us"] = 1e6 * clock_overhead_s();
  state.counters["ns_per_new_point"] =
      new_points > 0 ? 1e9 * (build_s + query_s) / static_cast<double>(new_points) : 0;
  state.counters["found"] = static_cast<double>(found) / frames / queries;
  // Windows vary (a scan of sky has no returns): the mean window, and the points actually
  // scanned per second.
  state.counters["window_points"] = static_cast<double>(window_points) / frames;
  state.counters["Gpts_per_s"] =
      query_s > 0 ? 1e-9 * static_cast<double>(window_points) * queries / query_s : 0;
  state.counters["mem_bytes"] = static_cast<double>(search->memory_bytes());
  state.counters["heap_bytes"] = static_cast<double>(heap_in_use() - heap_before);
  state.SetLabel(s.source);
}

// The floor of an incremental structure (issue 15): the newest scan's points touched once.
// A frame hashes the next scan of the stream (as cold as a sliding window's newest) with the
// voxel-hash kernel, one bucket or more a point, and groups its point indices by bucket with a
// counting sort, into buffers reused from frame to frame: hash_us + group_us = total_us. It is
// kept apart from the backend so that the floor does not move when the backend changes.
void bench_hash_floor(benchmark::State& state) {
  const Stream& s = stream();
  constexpr float kInvCell = 1.0f;  // voxel-hash's default 1 m cell
  std::vector<std::uint32_t> bucket, start, order;
  std::size_t next = 0;
  double hash_s = 0, group_s = 0;
  std::uint64_t points = 0;
  for (auto _ : state) {
    const ScanView& scan = s.scans[next++ % s.scans.size()];
    const auto n = static_cast<std::uint32_t>(scan.size());
    const std::uint32_t mask = std::bit_ceil(std::max<std::uint32_t>(n, 16)) - 1;
    const double t0 = cpu_seconds();
    bucket.resize(n);
    cell_buckets(scan.x, scan.y, scan.z, kInvCell, mask, bucket.data());
    benchmark::DoNotOptimize(bucket.data());
    const double t1 = cpu_seconds();
    start.assign(mask + 2, 0);
    order.resize(n);
    for (const std::uint32_t b : bucket) ++start[b + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    for (std::uint32_t i = 0; i < n; ++i) order[start[bucket[i]]++] = i;
    benchmark::DoNotOptimize(order.data());
    const double t2 = cpu_seconds();
    hash_s += t1 - t0 - clock_overhead_s();
    group_s += t2 - t1 - clock_overhead_s();
    points += n;
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["hash_us"] = 1e6 * hash_s / frames;
  state.counters["group_us"] = 1e6 * group_s / frames;
  state.counters["total_us"] = 1e6 * (hash_s + group_s) / frames;
  state.counters["ns_per_new_point"] =
      points > 0 ? 1e9 * (hash_s + group_s) / static_cast<double>(points) : 0;
  state.SetLabel(s.source);
}

void bench_track(benchmark::State& state, const std::string& backend, bool sliding, int n) {
  const Stream& s = stream();
  const std::span<const ScanView> scans(s.scans.data(), std::min<std::size_t>(s.scans.size(), 100));
  TrackerConfig config;
  config.backend = backend;
  config.integration.scans_per_frame = n;
  config.integration.sliding = sliding;
  const TrackStart start{scans.front().start_s(), s.target.front().cast<double>()};
  std::size_t frames = 0;
  double integrate_s = 0, search_s = 0, total_s = 0;
  for (auto _ : state) {
    const double t0 = cpu_seconds();
    const FrameResults result = track(scans, start, config);
    total_s += cpu_seconds() - t0;
    frames += result.size();
    for (const FrameResult& r : result) {
      integrate_s += r.integrate_s;
      search_s += r.search_s;
    }
    benchmark::DoNotOptimize(result.data());
  }
  state.counters["frames"] = static_cast<double>(frames) / static_cast<double>(state.iterations());
  state.counters["frame_us"] = 1e6 * total_s / static_cast<double>(frames);
  state.counters["integrate_us"] = 1e6 * integrate_s / static_cast<double>(frames);
  state.counters["search_us"] = 1e6 * search_s / static_cast<double>(frames);
  state.SetLabel(s.source + ", first " + std::to_string(scans.size()) + " scans");
}

const int kRegistered = [] {
  benchmark::RegisterBenchmark("Search/floor/hash-one-scan", bench_hash_floor)
      ->Unit(benchmark::kMicrosecond);
  for (const std::string& backend : search_backend_names()) {
    for (const bool sliding : {false, true}) {
      const std::string mode = sliding ? "sliding" : "tumbling";
      for (const int n : {1, 2, 5, 10, 20, 50})
        for (const int q : {1, 10, 100})
          benchmark::RegisterBenchmark(("Search/" + backend + "/" + mode +
                                        "/N:" + std::to_string(n) + "/Q:" + std::to_string(q))
                                           .c_str(),
                                       bench_search, backend, sliding, n, q)
              ->Unit(benchmark::kMicrosecond);
      for (const int n : {2, 50})
        benchmark::RegisterBenchmark(
            ("Track/" + backend + "/" + mode + "/N:" + std::to_string(n)).c_str(), bench_track,
            backend, sliding, n)
            ->Unit(benchmark::kMillisecond);
    }
  }
  return 0;
}();

}  // namespace
}  // namespace uavtrack
