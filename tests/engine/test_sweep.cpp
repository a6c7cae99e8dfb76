// The sweep engine: byte-identical results across thread counts and task orders, resuming after an
// interruption, shards merged into the unsharded result set.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "engine/sweep_scratch.hpp"
#include "engine/synthetic_recording.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/merge.hpp"
#include "uavtrack/engine/runner.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack::engine {
namespace {
namespace fs = std::filesystem;

using testing_support::result_files;

std::size_t count_partials(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    n += entry.path().filename().string().find(".partial-") != std::string::npos;
  return n;
}

class SweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = testing_support::new_suite_root("uavtrack_sweep_test_");
    testing_support::write_synthetic_recording(*root_ / "synthetic", 1.5, 7);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }

  static SweepSpec spec() {
    SweepSpec s;
    s.recordings = {*root_ / "synthetic"};
    s.scans_per_frame = {2, 5};
    s.sliding = {false, true};
    s.backends = {"brute"};
    const auto names = search_backend_names();
    if (names.size() > 1) s.backends.push_back(names.back());  // an extra (maybe approximate) one
    return s;
  }
  static SweepOptions options(const std::string& name, int threads) {
    return testing_support::quiet_sweep_options(*root_ / name, threads);
  }

  static fs::path* root_;
};
fs::path* SweepTest::root_ = nullptr;

TEST_F(SweepTest, PlanCoversEveryCombinationOnceWithDistinctHashes) {
  const SweepSpec s = spec();
  const Plan plan = make_plan(s, {{"rec-00000000", "rec", 10, 100, 0.1}}, "code-a");
  EXPECT_EQ(plan.combinations.size(), 3u * 2 * 2 * s.backends.size());
  EXPECT_EQ(plan.groups.size(), 2u * 2 * s.backends.size());
  std::set<std::string> hashes;
  for (const auto& c : plan.combinations) hashes.insert(c.hash);
  EXPECT_EQ(hashes.size(), plan.combinations.size());
  // The same spec gives the same hashes (they name result files across processes).
  EXPECT_EQ(make_plan(s, {{"rec-00000000", "rec", 10, 100, 0.1}}, "code-a").combinations[3].hash,
            plan.combinations[3].hash);
  // Every group member shares the group's window stream.
  for (const Group& g : plan.groups)
    for (std::size_t m : g.members) {
      EXPECT_EQ(plan.combinations[m].config.integration.scans_per_frame, g.scans_per_frame);
      EXPECT_EQ(plan.combinations[m].config.integration.sliding, g.sliding);
      EXPECT_EQ(plan.combinations[m].config.backend, g.backend);
    }
}

TEST_F(SweepTest, TheCodeIsPartOfEveryHashButNotOfTheIdentity) {
  const RecordingInfo rec{"rec-00000000", "rec", 10, 100, 0.1};
  const Plan a = make_plan(spec(), {rec}, "code-a"), b = make_plan(spec(), {rec}, "code-b");
  ASSERT_EQ(a.combinations.size(), b.combinations.size());
  for (std::size_t c = 0; c < a.combinations.size(); ++c) {
    EXPECT_NE(a.combinations[c].hash, b.combinations[c].hash);
    EXPECT_EQ(a.combinations[c].identity, b.combinations[c].identity);
  }
  for (std::size_t g = 0; g < a.groups.size(); ++g) EXPECT_NE(a.groups[g].hash, b.groups[g].hash);
}

TEST_F(SweepTest, AResumeUnderOtherCodeRecomputesEverything) {
  SweepOptions old_code = options("other_code", 2), new_code = old_code;
  old_code.code = "00000000000000aa";
  new_code.code = "00000000000000bb";
  old_code.timing = new_code.timing = true;
  old_code.timing_max_frames = new_code.timing_max_frames = 20;
  run_sweep(spec(), old_code);
  const SweepOutcome again = run_sweep(spec(), new_code);
  EXPECT_EQ(again.skipped, 0u);
  EXPECT_EQ(again.ran, again.plan.combinations.size());
  EXPECT_EQ(again.timed, again.plan.groups.size());
  const ResultStore store(new_code.out_dir);
  for (const Combination& c : again.plan.combinations)
    EXPECT_EQ(ResultStore::read_json(store.run_path(c.hash)).at("code"), new_code.code);
  for (const Group& g : again.plan.groups)
    EXPECT_EQ(ResultStore::read_json(store.timing_path(g.hash)).at("code"), new_code.code);
  EXPECT_EQ(ResultStore::read_json(store.manifest_path()).at("code"), new_code.code);
  // Back under the old code, its results are still there and still its own.
  EXPECT_EQ(run_sweep(spec(), old_code).ran, 0u);
}

TEST_F(SweepTest, ReusingResultsOfOtherCodeIsExplicitAndLoud) {
  SweepOptions old_code = options("reuse_code", 2), new_code = old_code;
  old_code.code = "00000000000000aa";
  new_code.code = "00000000000000bb";
  new_code.reuse_other_code = true;
  std::ostringstream log;
  new_code.log = &log;
  run_sweep(spec(), old_code);
  const SweepOutcome reused = run_sweep(spec(), new_code);
  EXPECT_EQ(reused.ran, 0u);
  EXPECT_EQ(reused.reused.size(), reused.plan.combinations.size());
  EXPECT_NE(log.str().find("NOT computed by this code (00000000000000bb)"), std::string::npos);
  EXPECT_NE(log.str().find("code 00000000000000aa: " +
                           std::to_string(reused.plan.combinations.size()) + " runs"),
            std::string::npos);
  const ResultStore store(new_code.out_dir);
  const auto run = ResultStore::read_json(store.run_path(reused.plan.combinations[0].hash));
  EXPECT_EQ(run.at("code"), old_code.code);
  EXPECT_EQ(run.at("reused_by_code"), new_code.code);
  EXPECT_EQ(ResultStore::read_json(store.info_path()).at("reused_from_other_code").size(),
            reused.plan.combinations.size());
}

TEST_F(SweepTest, ShardsPartitionTheGroups) {
  EXPECT_THROW(parse_shard("0/3"), UsageError);
  EXPECT_THROW(parse_shard("4/3"), UsageError);
  EXPECT_THROW(parse_shard("2"), UsageError);
  EXPECT_THROW(parse_shard("1/2x"), UsageError);
  const Shard a = parse_shard("2/3");
  EXPECT_EQ(a.index, 2);
  EXPECT_EQ(a.count, 3);
  for (std::size_t g = 0; g < 10; ++g) {
    int owners = 0;
    for (int k = 1; k <= 3; ++k) owners += in_shard(g, {k, 3});
    EXPECT_EQ(owners, 1);
  }
}

TEST_F(SweepTest, ResultsAreByteIdenticalForOneTwoAndFiveThreads) {
  const SweepOutcome one = run_sweep(spec(), options("threads1", 1));
  const SweepOutcome two = run_sweep(spec(), options("threads2", 2));
  // More threads than cores (and than some task lists): tasks finish in yet another order.
  run_sweep(spec(), options("threads5", 5));
  EXPECT_EQ(one.ran, one.plan.combinations.size());
  EXPECT_EQ(two.ran, two.plan.combinations.size());
  const auto a = result_files(*root_ / "threads1"), b = result_files(*root_ / "threads2");
  EXPECT_EQ(a.size(), one.plan.combinations.size() + 2);  // runs + manifest + recording
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, result_files(*root_ / "threads5"));
  // A run file holds a real evaluation.
  const auto run = ResultStore::read_json(
      ResultStore(*root_ / "threads1").run_path(one.plan.combinations[0].hash));
  EXPECT_GT(run.at("ape").at("matched").get<int>(), 10);
  EXPECT_LT(run.at("ape").at("mean").get<double>(), 1.0);
}

TEST_F(SweepTest, ResultsAreByteIdenticalWhenGroupsRunInAnotherOrder) {
  // One thread, shards run last first into one folder: every group starts in another order
  // than plan order (and so every window is built after other groups' windows).
  std::size_t ran = 0;
  for (int k = 3; k >= 1; --k) {
    SweepOptions o = options("reordered", 1);
    o.shard = {k, 3};
    ran += run_sweep(spec(), o).ran;
  }
  const SweepOutcome in_order = run_sweep(spec(), options("in_order", 1));
  EXPECT_EQ(ran, in_order.plan.combinations.size());
  EXPECT_EQ(result_files(*root_ / "reordered"), result_files(*root_ / "in_order"));
}

TEST_F(SweepTest, ARerunSkipsFinishedWork) {
  run_sweep(spec(), options("rerun", 2));
  const auto before = result_files(*root_ / "rerun");
  const SweepOutcome again = run_sweep(spec(), options("rerun", 2));
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, again.plan.combinations.size());
  EXPECT_EQ(result_files(*root_ / "rerun"), before);
}

TEST_F(SweepTest, ResumesAfterAnInterruptionToTheSameBytes) {
  std::atomic<bool> stop{false};
  std::size_t stored = 0;
  SweepOptions o = options("interrupted", 1);
  o.stop = &stop;
  o.timing = true;  // the stop also skips the timing pass
  o.on_run_stored = [&](const Combination&) {
    if (++stored == 4) stop = true;
  };
  const SweepOutcome first = run_sweep(spec(), o);
  EXPECT_TRUE(first.interrupted);
  EXPECT_GE(first.ran, 4u);
  EXPECT_LT(first.ran, first.plan.combinations.size());
  EXPECT_EQ(count_partials(*root_ / "interrupted"), 0u);

  const SweepOutcome resumed = run_sweep(spec(), options("interrupted", 2));
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.skipped, first.ran);
  EXPECT_EQ(resumed.skipped + resumed.ran, resumed.plan.combinations.size());

  run_sweep(spec(), options("uninterrupted", 2));
  EXPECT_EQ(result_files(*root_ / "interrupted"), result_files(*root_ / "uninterrupted"));
}

// A finished sweep run again reads no scans (planned from a lazy open); one with work left
// checks every block first, so a damaged payload is still refused before anything runs.
TEST_F(SweepTest, ScansAreVerifiedOnlyWhenThereIsWorkLeft) {
  const fs::path rec = *root_ / "damaged_later";
  fs::remove_all(rec);
  fs::copy(*root_ / "synthetic", rec, fs::copy_options::recursive);
  SweepSpec s = spec();
  s.recordings = {rec};
  const SweepOutcome first = run_sweep(s, options("verified_once", 1));
  ASSERT_GT(first.ran, 0u);
  // A byte of a block's payload: the lazy open (headers, index) still accepts the file, the
  // full check does not.
  const fs::path file = rec / "scans.utr";
  bool damaged = false;
  for (std::uintmax_t at = fs::file_size(file) / 2; !damaged && at < fs::file_size(file); at += 3) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at));
    const char was = static_cast<char>(f.get());
    f.seekp(static_cast<std::streamoff>(at));
    f.put(static_cast<char>(was ^ 0x5a));
    f.close();
    bool lazy_ok = true, full_ok = true;
    try { Recording::open(rec, Verify::lazy); } catch (const InputError&) { lazy_ok = false; }
    try { Recording::open(rec, Verify::all); } catch (const InputError&) { full_ok = false; }
    damaged = lazy_ok && !full_ok;
    if (!damaged) {
      std::fstream g(file, std::ios::in | std::ios::out | std::ios::binary);
      g.seekp(static_cast<std::streamoff>(at));
      g.put(was);
    }
  }
  ASSERT_TRUE(damaged);
  const SweepOutcome again = run_sweep(s, options("verified_once", 1));
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, first.ran);
  s.scans_per_frame = {2, 5, 10};  // new combinations: the scans are read, so checked first
  EXPECT_THROW(run_sweep(s, options("verified_once", 1)), InputError);
}

TEST_F(SweepTest, ACorruptRunFileIsRedone) {
  const SweepOutcome first = run_sweep(spec(), options("corrupt", 2));
  const ResultStore store(*root_ / "corrupt");
  const std::string hash = first.plan.combinations[1].hash;
  const auto good = result_files(*root_ / "corrupt");
  std::ofstream(store.run_path(hash), std::ios::trunc) << "{\"hash\": \"" << hash;  // truncated
  EXPECT_FALSE(store.has_run(hash));
  const SweepOutcome again = run_sweep(spec(), options("corrupt", 2));
  EXPECT_EQ(again.ran, 1u);
  EXPECT_EQ(result_files(*root_ / "corrupt"), good);
}

TEST_F(SweepTest, MergedShardsEqualTheUnshardedSweep) {
  std::vector<fs::path> shards;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    SweepOptions o = options("shard" + std::to_string(k), 2);
    o.shard = {k, 3};
    o.timing = k == 1;  // timing files are merged too, but never compared
    total += run_sweep(spec(), o).ran;
    shards.push_back(o.out_dir);
  }
  const SweepOutcome whole = run_sweep(spec(), options("unsharded", 2));
  EXPECT_EQ(total, whole.plan.combinations.size());
  const MergeOutcome merged = merge_shards(shards, *root_ / "merged");
  EXPECT_EQ(merged.runs, whole.plan.combinations.size());
  EXPECT_EQ(merged.missing, 0u);
  EXPECT_EQ(result_files(*root_ / "merged"), result_files(*root_ / "unsharded"));
  EXPECT_TRUE(fs::exists(*root_ / "merged" / "timing" / "sweep-info.json"));
}

TEST_F(SweepTest, MergeRejectsShardsOfDifferentSweeps) {
  SweepOptions a = options("other_a", 2), b = options("other_b", 2);
  SweepSpec s = spec();
  run_sweep(s, a);
  s.radii = {0.7};
  run_sweep(s, b);
  EXPECT_THROW(merge_shards({a.out_dir, b.out_dir}, *root_ / "other_merged"), InputError);
  EXPECT_FALSE(fs::exists(*root_ / "other_merged"));
  EXPECT_THROW(merge_shards({*root_ / "synthetic"}, *root_ / "other_merged"), InputError);
}

TEST_F(SweepTest, TimingPassWritesOneFilePerGroup) {
  SweepOptions o = options("timed", 2);
  o.timing = true;
  o.timing_max_frames = 30;
  const SweepOutcome outcome = run_sweep(spec(), o);
  EXPECT_EQ(outcome.timed, outcome.plan.groups.size());
  const ResultStore store(o.out_dir);
  for (const Group& g : outcome.plan.groups) {
    const auto t = ResultStore::read_json(store.timing_path(g.hash));
    EXPECT_GE(t.at("frames_timed").get<int>(), 1);
    EXPECT_GT(t.at("latency_s").at("total").at("p50").get<double>(), 0.0);
  }
  EXPECT_TRUE(fs::exists(store.info_path()));
}

// --timing-frames below the probe's 20 frames: at most that many timed (the probe is capped too).
TEST_F(SweepTest, TimingFramesBelowTheProbeLengthAreHonoured) {
  SweepOptions o = options("few_timed", 1);
  o.timing = true;
  o.timing_max_frames = 5;
  const SweepOutcome outcome = run_sweep(spec(), o);
  ASSERT_GT(outcome.timed, 0u);
  const ResultStore store(o.out_dir);
  for (const Group& g : outcome.plan.groups) {
    const auto t = ResultStore::read_json(store.timing_path(g.hash));
    EXPECT_GE(t.at("frames_timed").get<int>(), 1);
    EXPECT_LE(t.at("frames_timed").get<int>(), 5);
  }
}

// A timing file stands for the options and the machine it was measured with: a rerun with the
// same keeps it, one with other timing options measures again (it reported the old
// measurements under the new description), and so does one on another machine.
TEST_F(SweepTest, TimingIsRemeasuredUnderOtherTimingOptionsOrOnAnotherMachine) {
  SweepOptions o = options("retimed", 1);
  o.timing = true;
  o.timing_max_frames = 25;
  const std::size_t groups = run_sweep(spec(), o).timed;
  ASSERT_GT(groups, 0u);
  EXPECT_EQ(run_sweep(spec(), o).timed, 0u) << "same options, same machine: kept";

  o.timing_max_frames = 21;
  EXPECT_EQ(run_sweep(spec(), o).timed, groups) << "other options: measured again";
  const ResultStore store(o.out_dir);
  const SweepOutcome kept = run_sweep(spec(), o);
  EXPECT_EQ(kept.timed, 0u);
  for (const Group& g : kept.plan.groups) {
    const auto t = ResultStore::read_json(store.timing_path(g.hash));
    EXPECT_EQ(t.at("measured_with").at("max_frames"), 21);
    EXPECT_LE(t.at("frames_timed").get<int>(), 21);
  }

  // The same file moved to another machine: its conditions name that machine, not this one.
  const fs::path file = store.timing_path(kept.plan.groups.front().hash);
  nlohmann::json moved = ResultStore::read_json(file);
  moved["measured_with"]["machine"]["cpu"] = "another CPU";
  ResultStore::write_json(file, moved);
  EXPECT_EQ(run_sweep(spec(), o).timed, 1u);
}

// The run files of a result folder without the record of how their frames came about (which
// the exact-backend shortcut changes and nothing else): hash -> JSON.
std::map<std::string, nlohmann::json> runs_without_frame_source(const fs::path& dir) {
  std::map<std::string, nlohmann::json> runs;
  for (const auto& entry : fs::directory_iterator(dir / "runs")) {
    nlohmann::json run = ResultStore::read_json(entry.path());
    run["frames"].erase("computed_by_backend");
    run["frames"].erase("compared_with_brute");
    runs[entry.path().stem().string()] = run;
  }
  return runs;
}

SweepSpec exact_backends_spec(SweepSpec s) {
  s.backends = {std::string(kReferenceBackend)};
  for (const SearchBackendEntry* b : search_backends())
    if (b->name != kReferenceBackend && b->exact) s.backends.emplace_back(b->name);
  return s;
}

TEST_F(SweepTest, SharingBruteForceWithExactBackendsGivesTheSameResultsAsRunningThem) {
  const SweepSpec s = exact_backends_spec(spec());
  ASSERT_GE(s.backends.size(), 2u);  // every build has exact backends besides brute
  SweepOptions shared = options("exact_shared", 2), full = options("exact_full", 2);
  shared.verify_frames = 10;
  full.exact_backends = ExactBackends::run;
  const SweepOutcome a = run_sweep(s, shared);
  const SweepOutcome b = run_sweep(s, full);
  EXPECT_EQ(a.shared, (s.backends.size() - 1) * 2 * 2);  // every exact group: 2 N x 2 modes
  EXPECT_EQ(a.diverged, 0u);
  EXPECT_EQ(b.shared, 0u);
  EXPECT_EQ(a.ran, b.ran);
  EXPECT_EQ(runs_without_frame_source(shared.out_dir), runs_without_frame_source(full.out_dir));
  // Each run file says how its frames came about.
  for (const Combination& c : a.plan.combinations) {
    const auto shortcut = ResultStore::read_json(ResultStore(shared.out_dir).run_path(c.hash));
    const auto own = ResultStore::read_json(ResultStore(full.out_dir).run_path(c.hash));
    const std::size_t count = own.at("frames").at("count");
    EXPECT_EQ(own.at("frames").at("computed_by_backend"), count);
    EXPECT_EQ(own.at("frames").at("compared_with_brute"), 0);
    const std::size_t verified = c.config.backend == "brute" ? 0 : 10;
    EXPECT_EQ(shortcut.at("frames").at("computed_by_backend"),
              c.config.backend == "brute" ? count : verified);
    EXPECT_EQ(shortcut.at("frames").at("compared_with_brute"), verified);
  }
}

TEST_F(SweepTest, VerifyingEveryFrameComparesTheWholeRecording) {
  const SweepSpec s = exact_backends_spec(spec());
  ASSERT_GE(s.backends.size(), 2u);  // every build has exact backends besides brute
  SweepOptions o = options("exact_verify_all", 2);
  o.verify_frames = kVerifyAllFrames;
  const SweepOutcome outcome = run_sweep(s, o);
  EXPECT_EQ(outcome.diverged, 0u);
  for (const Combination& c : outcome.plan.combinations) {
    if (c.config.backend == "brute") continue;
    const auto frames =
        ResultStore::read_json(ResultStore(o.out_dir).run_path(c.hash)).at("frames");
    EXPECT_GT(frames.at("count").get<int>(), 10);
    EXPECT_EQ(frames.at("computed_by_backend"), frames.at("count"));
    EXPECT_EQ(frames.at("compared_with_brute"), frames.at("count"));
  }
}

TEST_F(SweepTest, TrackerProfilesAreAnAxisAndRobustSkipsApproximateBackends) {
  SweepSpec s = spec();
  s.backends = {"brute", "pcl-voxelgrid"};  // exact and approximate
  s.trackers = load_profiles({"paper", "robust"});
  const Plan plan = make_plan(s, {{"rec-00000000", "rec", 10, 100, 0.1}}, "code-a");
  std::size_t paper = 0, robust = 0;
  for (const Combination& c : plan.combinations) {
    if (c.tracker == "paper") ++paper;
    if (c.tracker == "robust") {
      ++robust;
      EXPECT_EQ(c.config.loop(), TrackerLoop::robust);
      EXPECT_EQ(c.config.backend, "brute") << "the robust lane needs the points themselves";
    }
  }
  EXPECT_EQ(paper, 3u * 2 * 2 * 2);   // filters x N x modes x backends
  EXPECT_EQ(robust, 3u * 2 * 2 * 1);  // the exact backend only
  EXPECT_EQ(manifest(s, plan).at("trackers").size(), 2u);

  s.backends = {"brute"};
  s.filters = {FilterKind::kf};
  SweepOptions o = options("profiles", 2);
  const SweepOutcome out = run_sweep(s, o);
  ASSERT_EQ(out.plan.combinations.size(), 2u * 2 * 2);
  for (const Combination& c : out.plan.combinations) {
    const auto run = ResultStore::read_json(ResultStore(o.out_dir).run_path(c.hash));
    EXPECT_EQ(run.at("tracker"), c.tracker);
  }
  s.trackers.push_back(s.trackers.front());
  EXPECT_THROW(validate(s), SettingError);  // a profile named twice
}

// authors and paper-as-run differ only in integration.sliding, which the modes axis sets: their
// combinations would share hashes and run files, each labelled by either name.
TEST_F(SweepTest, ProfilesThatDifferOnlyInTheModeAreRefused) {
  SweepSpec s = spec();
  s.trackers = load_profiles({"authors", "paper-as-run"});
  try {
    validate(s);
    ADD_FAILURE() << "authors and paper-as-run swept side by side";
  } catch (const SettingError& e) {
    EXPECT_NE(std::string(e.what()).find("'authors' and 'paper-as-run'"), std::string::npos)
        << e.what();
  }
  s.trackers = load_profiles({"authors", "paper"});
  validate(s);
}

TEST_F(SweepTest, AProfilesLongerWindowRunsInAGroupOfItsOwn) {
  SweepSpec s = spec();
  s.backends = {"brute"};
  s.filters = {FilterKind::kf};
  s.trackers = load_profiles({"paper", "authors"});
  const SweepOptions o = options("authors_window", 2);
  const SweepOutcome out = run_sweep(s, o);
  std::map<std::tuple<std::string, ScanCount, bool>, int> frames;
  for (const Group& g : out.plan.groups)
    for (std::size_t m : g.members) {
      const Combination& c = out.plan.combinations[m];
      EXPECT_EQ(g.extra_scans, c.tracker == "authors" ? 1 : 0);
      const auto run = ResultStore::read_json(ResultStore(o.out_dir).run_path(c.hash));
      frames[{c.tracker, g.scans_per_frame, g.sliding}] = run.at("frames").at("count");
    }
  ASSERT_EQ(frames.size(), 2u * 2 * 2);
  for (const ScanCount n : s.scans_per_frame) {  // sliding windows of N + 1: a frame fewer
    const int authors = frames[{"authors", n, true}], paper = frames[{"paper", n, true}];
    EXPECT_EQ(authors + 1, paper) << n.label();
  }
}

TEST_F(SweepTest, AdaptiveIntegrationIsAScansValueWithAGroupPerCombination) {
  EXPECT_EQ(ScanCount::parse("adaptive"), ScanCount::adaptive());
  EXPECT_EQ(ScanCount::parse("5"), ScanCount(5));
  EXPECT_THROW(ScanCount::parse("0"), SettingError);
  EXPECT_THROW(ScanCount::parse("5x"), SettingError);
  EXPECT_EQ(ScanCount::adaptive().label(), "adaptive");
  EXPECT_FALSE(ScanCount(-1).is_adaptive());  // a bad N, not the old sentinel
  EXPECT_LT(ScanCount::adaptive(), ScanCount(1));  // the report's column order
  SweepSpec s = spec();
  s.backends = {"brute"};
  s.filters = {FilterKind::kf, FilterKind::cv};
  s.scans_per_frame = {2, ScanCount::adaptive()};
  const Plan plan = make_plan(s, {{"rec-00000000", "rec", 10, 100, 0.1}}, "code-a");
  // Tumbling and sliding at N = 2 (one group each, both filters); adaptive is tumbling only,
  // and each adaptive combination chooses its own frames: a group of its own.
  EXPECT_EQ(plan.combinations.size(), 2u * 2 + 2);
  EXPECT_EQ(plan.groups.size(), 2u + 2);
  std::size_t adaptive = 0;
  for (const Group& g : plan.groups) {
    if (!g.scans_per_frame.is_adaptive()) continue;
    ++adaptive;
    EXPECT_FALSE(g.sliding);
    ASSERT_EQ(g.members.size(), 1u);
    EXPECT_TRUE(plan.combinations[g.members[0]].config.integration.adaptive.has_value());
  }
  EXPECT_EQ(adaptive, 2u);
  for (const Combination& c : plan.combinations)
    if (!c.config.integration.scan_count().is_adaptive()) {
      EXPECT_FALSE(c.config.integration.adaptive.has_value());
      EXPECT_FALSE(to_json(c.config)["integration"].contains("adaptive"));
    }
  EXPECT_EQ(manifest(s, plan).at("scans"), nlohmann::json({2, "adaptive"}));

  s.sliding = {false};
  SweepOptions o = options("adaptive", 2);
  const SweepOutcome out = run_sweep(s, o);
  for (const Combination& c : out.plan.combinations) {
    const auto run = ResultStore::read_json(ResultStore(o.out_dir).run_path(c.hash));
    EXPECT_EQ(run.at("scans"), json_io::write(c.config.integration.scan_count()));
    EXPECT_GT(run.at("frames").at("count").get<int>(), 0);
  }
  const SweepSpec from_file = spec_from_json({{"scans", {2, "adaptive"}}}, "sweep.json");
  EXPECT_EQ(from_file.scans_per_frame, (std::vector<ScanCount>{2, ScanCount::adaptive()}));
  // The field reader's errors name the file and the element, in --scans' words.
  for (const auto& [bad, why] : {std::pair{nlohmann::json{2, "fast"}, "got 'fast'"},
                                 std::pair{nlohmann::json{2, 0}, "got '0'"},
                                 std::pair{nlohmann::json{2, 2.5}, "got '2.5'"}})
    try {
      spec_from_json({{"scans", bad}}, "sweep.json");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("sweep.json: scans[1]: N must be at least 1 or 'adaptive', ") + why);
    }
}

// The modes axis sets sliding windows over a profile made for tumbling ones (robust's slices):
// what sliding makes moot is dropped there, kept in tumbling windows, and every combination is
// one validate() accepts.
TEST_F(SweepTest, TheModesAxisDropsWhatSlidingWindowsMakeMoot) {
  SweepSpec s = spec();
  s.backends = {"brute"};
  s.filters = {FilterKind::kf};
  s.trackers = load_profiles({"robust"});
  ASSERT_GT(s.trackers.front().config.measurement.slice_scans, 0);
  s.trackers.front().config.output.every_scan = true;
  const Plan plan = make_plan(s, {{"rec-00000000", "rec", 10, 100, 0.1}}, "code-a");
  std::size_t sliding = 0, tumbling = 0;
  for (const Combination& c : plan.combinations) {
    EXPECT_NO_THROW(validate(c.config));
    const TrackerConfig& profile = s.trackers.front().config;
    if (c.config.integration.sliding) {
      ++sliding;
      EXPECT_EQ(c.config.measurement.slice_scans, 0);
      EXPECT_FALSE(c.config.output.every_scan);
    } else {
      ++tumbling;
      EXPECT_EQ(c.config.measurement.slice_scans, profile.measurement.slice_scans);
      EXPECT_TRUE(c.config.output.every_scan);
    }
  }
  EXPECT_EQ(sliding, s.scans_per_frame.size());
  EXPECT_EQ(tumbling, s.scans_per_frame.size());
}

TEST_F(SweepTest, TheOctomapSceneStoreGivesTheSameBytesForAnyThreadCount) {
  SweepSpec s = spec();
  s.backends = {"brute"};
  s.filters = {FilterKind::kf};
  s.trackers = load_profiles({"robust"});
  s.trackers.front().name = "robust-octomap";
  s.trackers.front().config.background.store = SceneStore::octomap;
  run_sweep(s, options("octomap1", 1));
  run_sweep(s, options("octomap2", 2));
  const auto one = result_files(*root_ / "octomap1");
  EXPECT_EQ(one, result_files(*root_ / "octomap2"));
  bool recorded = false;  // the runs say which store they used
  for (const auto& [path, bytes] : one)
    recorded = recorded || bytes.find(R"("store":"octomap")") != std::string::npos;
  EXPECT_TRUE(recorded);
}

TEST_F(SweepTest, BadSpecsAreUsageErrors) {
  SweepSpec s = spec();
  s.scans_per_frame = {0};
  EXPECT_THROW(run_sweep(s, options("bad", 1)), UsageError);
  s = spec();
  s.backends = {"no-such-backend"};
  EXPECT_THROW(run_sweep(s, options("bad", 1)), UsageError);
  s = spec();
  s.filters = {};
  EXPECT_THROW(run_sweep(s, options("bad", 1)), UsageError);
  s = spec();
  s.scans_per_frame = {2, 2};
  EXPECT_THROW(run_sweep(s, options("bad", 1)), UsageError);
  EXPECT_FALSE(fs::exists(*root_ / "bad" / "sweep.json"));
}

TEST_F(SweepTest, ConfigFileKeysOverrideTheDefaults) {
  const nlohmann::json j = {{"filters", {"kf"}},
                            {"scans", {3, 4}},
                            {"modes", {"sliding"}},
                            {"backends", {"all"}},
                            {"tracker", {{"radius_m", 0.6}}}};
  const SweepSpec s = spec_from_json(j, "sweep.json");
  EXPECT_EQ(s.filters, std::vector<FilterKind>{FilterKind::kf});
  EXPECT_EQ(s.scans_per_frame, (std::vector<ScanCount>{3, 4}));
  EXPECT_EQ(s.sliding, std::vector<bool>{true});
  EXPECT_EQ(s.backends, search_backend_names());
  EXPECT_DOUBLE_EQ(s.base.radius_m, 0.6);
  auto error = [](const nlohmann::json& bad) {
    try {
      spec_from_json(bad, "sweep.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"filterz", {"kf"}}}), "sweep.json: filterz: unknown key");
  EXPECT_EQ(error({{"tracker", {{"kf", {{"sigma_q", 1}}}}}}),
            "sweep.json: tracker.kf.sigma_q: unknown key");
  EXPECT_EQ(error({{"ape", {{"allign", true}}}}), "sweep.json: ape.allign: unknown key");
  EXPECT_EQ(error({{"scans", "2"}}), "sweep.json: scans: expected an array, found string");
  EXPECT_EQ(error({{"modes", {"sideways"}}}),
            "sweep.json: modes[0]: expected one of \"tumbling\", \"sliding\", found \"sideways\"");
  EXPECT_EQ(error({{"radii", nlohmann::json::array()}}), "sweep.json: radii: no value given");
}

TEST_F(SweepTest, EachProfileKeepsItsRadiusUnlessRadiiAreSwept) {
  SweepSpec s = spec();
  s.filters = {FilterKind::kf};
  s.trackers = load_profiles({"paper", "authors"});
  const std::vector<RecordingInfo> rec{{"rec-00000000", "rec", 10, 100, 0.1}};
  auto radii = [&](const Plan& plan) {
    std::map<std::string, std::set<double>> out;
    for (const Combination& c : plan.combinations) out[c.tracker].insert(c.config.radius_m);
    return out;
  };
  ASSERT_TRUE(s.radii.empty());  // the default: nothing overrides a profile
  EXPECT_EQ(radii(make_plan(s, rec, "code-a")),
            (std::map<std::string, std::set<double>>{{"authors", {0.2}}, {"paper", {0.5}}}));
  s.radii = {0.3, 0.7};
  validate(s);
  EXPECT_EQ(
      radii(make_plan(s, rec, "code-a")),
      (std::map<std::string, std::set<double>>{{"authors", {0.3, 0.7}}, {"paper", {0.3, 0.7}}}));
}

}  // namespace
}  // namespace uavtrack::engine
