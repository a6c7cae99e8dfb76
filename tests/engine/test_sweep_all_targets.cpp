// sweep --all-targets (SweepSpec::all_targets): the multi-target tracker per recording x profile
// x N x mode, its metrics in runs/<hash>.json as run --all-targets computes them, resumed and
// byte-identical across thread counts; its config key and what it refuses.
#include <gtest/gtest.h>


#include "engine/sweep_scratch.hpp"
#include "engine/synthetic_recording.hpp"
#include "engine/two_movers_recording.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/merge.hpp"
#include "uavtrack/engine/runner.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/eval/all_targets.hpp"

namespace uavtrack::engine {
namespace {
namespace fs = std::filesystem;

using testing_support::result_files;

class AllTargetsSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = testing_support::new_suite_root("uavtrack_all_targets_sweep_");
    testing_support::two_movers_recording(*root_);
    testing_support::write_synthetic_recording(*root_ / "one_target", 1.0, 5);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static SweepSpec spec() {
    SweepSpec s;
    s.recordings = {*root_ / "two_movers"};
    s.scans_per_frame = {5, 10};
    s.all_targets = true;
    default_all_targets_trackers(s);  // robust, as the command line without --trackers
    return s;
  }
  static SweepOptions options(const std::string& name, int threads) {
    return testing_support::quiet_sweep_options(*root_ / name, threads);
  }
  static fs::path* root_;
};
fs::path* AllTargetsSweep::root_ = nullptr;

TEST_F(AllTargetsSweep, StoresEachCellsMotMetricsAsRunAllTargetsComputesThem) {
  SweepOptions timed = options("metrics", 2);
  timed.timing = true;  // asked for, and still none: nothing of it is a single-target latency
  const SweepOutcome out = run_sweep(spec(), timed);
  ASSERT_EQ(out.plan.combinations.size(), 2u);  // one recording x robust x N 5, 10 x tumbling
  EXPECT_EQ(out.ran, 2u);
  EXPECT_EQ(out.timed, 0u);
  const ResultStore store(*root_ / "metrics");
  const nlohmann::json manifest = ResultStore::read_json(store.manifest_path());
  ASSERT_TRUE(manifest.contains("all_targets"));
  EXPECT_EQ(manifest.at("all_targets").at("lifecycle").at("confirm_hits"), 3);
  const TrackableRecording tracked(Recording::open(*root_ / "two_movers"));
  std::vector<nlohmann::json> scans;
  for (const Combination& c : out.plan.combinations) {
    EXPECT_EQ(c.tracker, "robust");
    const nlohmann::json run = ResultStore::read_json(store.run_path(c.hash));
    EXPECT_EQ(run.at("kind"), "all_targets");
    EXPECT_EQ(run.at("hash"), c.hash);
    EXPECT_EQ(run.at("identity"), c.identity);
    EXPECT_EQ(run.at("tracker"), "robust");
    EXPECT_EQ(run.at("mode"), "tumbling");
    EXPECT_EQ(run.at("config").at("integration").at("scans"), run.at("scans"));
    scans.push_back(run.at("scans"));
    EXPECT_EQ(run.at("targets"), nlohmann::json::array({"uav", "other"}));
    EXPECT_EQ(run.at("tracks"), 2);
    EXPECT_EQ(run.at("track_table").size(), 2u);
    EXPECT_EQ(run.at("summary").at("IDSW"), 0);
    EXPECT_GT(run.at("summary").at("IDF1").get<double>(), 0.6);
    // The very numbers of one run --all-targets with this configuration.
    const AllTargetsEvaluation e = evaluate_all_targets(tracked, c.config, MultiTargetOptions{});
    EXPECT_EQ(run.at("summary"), nlohmann::json::parse(mot_summary(e.metrics).dump()));
    EXPECT_EQ(run.at("frames"), e.run.frame_stamps_s.size());
  }
  EXPECT_EQ(scans, (std::vector<nlohmann::json>{5, 10}));
  EXPECT_NE(out.plan.combinations[0].hash, out.plan.combinations[1].hash);
}

TEST_F(AllTargetsSweep, AResumeReusesTheRunsAndTheBytesDoNotDependOnTheThreads) {
  const SweepSpec s = spec();
  const SweepOutcome first = run_sweep(s, options("two_threads", 2));
  EXPECT_EQ(first.ran, 2u);
  const auto bytes = result_files(*root_ / "two_threads");
  const SweepOutcome again = run_sweep(s, options("two_threads", 2));
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, 2u);
  EXPECT_EQ(result_files(*root_ / "two_threads"), bytes);
  run_sweep(s, options("one_thread", 1));
  EXPECT_EQ(result_files(*root_ / "one_thread"), bytes);
}

TEST_F(AllTargetsSweep, ShardsMergeToTheUnshardedBytesAndOtherCodesRunsAreReusedWhenAsked) {
  SweepSpec s = spec();
  s.scans_per_frame = {10};
  s.sliding = {false};
  s.recordings.push_back(*root_ / "two_movers_again");  // two runs, one per shard
  fs::copy(*root_ / "two_movers", *root_ / "two_movers_again");
  SweepOptions whole = options("whole", 2);
  whole.code = "00000000000000aa";
  run_sweep(s, whole);
  std::vector<fs::path> shards;
  for (int k = 1; k <= 2; ++k) {
    SweepOptions shard = options("shard" + std::to_string(k), 1);
    shard.code = whole.code;
    shard.shard = {k, 2};
    EXPECT_EQ(run_sweep(s, shard).ran, 1u);
    shards.push_back(shard.out_dir);
  }
  EXPECT_EQ(merge_shards(shards, *root_ / "merged").runs, 2u);
  EXPECT_EQ(result_files(*root_ / "merged"), result_files(whole.out_dir));
  // Another build's resume into the same folder: recomputed unless told to reuse.
  SweepOptions other = options("whole", 2);
  other.code = "00000000000000bb";
  other.reuse_other_code = true;
  const SweepOutcome reused = run_sweep(s, other);
  EXPECT_EQ(reused.ran, 0u);
  EXPECT_EQ(reused.reused.size(), 2u);
}

TEST_F(AllTargetsSweep, ARecordingWithOneTargetIsRefusedNamingItBeforeAnythingIsWritten) {
  SweepSpec s = spec();
  s.recordings = {*root_ / "two_movers", *root_ / "one_target"};
  try {
    run_sweep(s, options("one_target_sweep", 1));
    FAIL() << "a one-target recording was swept";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("one_target: targets: "), std::string::npos) << what;
    EXPECT_NE(what.find("this one has 1"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(*root_ / "one_target_sweep" / "sweep.json"));
}

TEST_F(AllTargetsSweep, TheConfigKeyIsStrictAndASingleTargetSweepKeepsItsManifest) {
  const fs::path file = *root_ / "sweep.json";
  const SweepSpec read = spec_from_json(nlohmann::json{{"all_targets", true}}, file);
  EXPECT_TRUE(read.all_targets);
  EXPECT_FALSE(spec_from_json(nlohmann::json::object(), file).all_targets);
  for (const nlohmann::json& bad : {nlohmann::json{{"all_targets", "yes"}},
                                    nlohmann::json{{"all_targets", 1}},
                                    nlohmann::json{{"all_target", true}}}) {
    try {
      spec_from_json(bad, file);
      ADD_FAILURE() << bad.dump() << " was accepted";
    } catch (const InputError& e) {
      const std::string key = bad.begin().key();
      EXPECT_NE(std::string(e.what()).find("sweep.json: " + key), std::string::npos) << e.what();
    }
  }
  SweepSpec single = spec();
  single.all_targets = false;
  single.trackers.clear();
  EXPECT_FALSE(manifest(single, make_plan(single, {}, "c")).contains("all_targets"));
}

TEST_F(AllTargetsSweep, SingleTargetAxesAdaptiveNAndProfilesWithoutTheSceneModelAreRefused) {
  const auto field_of = [](const SweepSpec& s) -> std::string {
    try {
      validate(s);
    } catch (const SettingError& e) {
      return e.field();
    }
    return "accepted";
  };
  EXPECT_EQ(field_of(spec()), "accepted");
  SweepSpec filters = spec();
  filters.filters = {FilterKind::kf};
  EXPECT_EQ(field_of(filters), "filters");
  SweepSpec backends = spec();
  backends.backends = {"brute", "nanoflann"};
  EXPECT_EQ(field_of(backends), "backends");
  SweepSpec radii = spec();
  radii.radii = {0.4};
  EXPECT_EQ(field_of(radii), "radii");
  SweepSpec adaptive = spec();
  adaptive.scans_per_frame = {5, ScanCount::adaptive()};
  EXPECT_EQ(field_of(adaptive), "scans");
  SweepSpec paper = spec();
  paper.trackers = load_profiles({"paper"});
  EXPECT_EQ(field_of(paper), "trackers");
  SweepSpec base = spec();
  base.trackers.clear();  // the base configuration has no background model
  EXPECT_EQ(field_of(base), "trackers");
}

}  // namespace
}  // namespace uavtrack::engine
