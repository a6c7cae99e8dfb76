// `uavtrack run --all-targets` end to end on a recording of two movers (the track layer's
// synthetic hall, two targets in recording.json): one TUM file per track, the track table and the
// multi-target metrics, re-runs into the same folder, and the options it refuses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "engine/two_movers_recording.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;
using namespace cli_test;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing_support::two_movers_recording;

TEST(CliAllTargets, EveryMoverIsOneTrackWithItsFileTheTableAndTheMetrics) {
  const fs::path dir = scratch_dir("all_targets");
  const fs::path rec = two_movers_recording(dir), out = dir / "out";
  const CliRun r = run_cli(
      "run " + quoted(rec) + " --tracker robust --scans 5 --all-targets -o " + quoted(out), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 tracks"));
  EXPECT_THAT(r.out, HasSubstr("ID switches / frag.   0 / 0\n"));
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("targets"), nlohmann::json::array({"uav", "other"}));
  EXPECT_EQ(summary.at("tracks"), 2);
  EXPECT_EQ(summary.at("frames"), 160);
  const auto& clear = summary.at("metrics").at("CLEAR");
  EXPECT_EQ(clear.at("CLR_FP"), 0);
  EXPECT_EQ(clear.at("IDSW"), 0);
  // Nothing is found while the scene is learned (3 s); both are tracked from about 3.6 s on.
  EXPECT_GT(clear.at("MOTA").get<double>(), 0.45);
  EXPECT_GT(summary.at("summary").at("IDF1").get<double>(), 0.6);
  const std::string table = slurp(out / "tracks.csv");
  EXPECT_THAT(table, StartsWith("id,born_s,confirmed_s,ended_s,end,outputs,detections,points,file\n"
                                "1,"));
  EXPECT_THAT(table, HasSubstr(",recording_end,"));
  EXPECT_EQ(lines(table), 3u);
  for (const char* file : {"track_1.tum", "track_2.tum"}) {
    const Trajectory t = read_tum(out / file);
    EXPECT_GT(t.size(), 50u) << file;
  }
  // The same folder again: an earlier run's track file is replaced with the folder, anything
  // else in it is not ours to replace.
  write_tum(out / "track_7.tum", read_tum(out / "track_1.tum"));
  const std::string rerun =
      "run " + quoted(rec) + " --tracker robust --scans 5 --all-targets -o " + quoted(out);
  ASSERT_EQ(run_cli(rerun, dir).code, 0);
  EXPECT_FALSE(fs::exists(out / "track_7.tum"));
  { std::ofstream(out / "notes.txt") << "mine\n"; }
  const CliRun refused = run_cli(rerun, dir);
  EXPECT_EQ(refused.code, 2);
  EXPECT_THAT(refused.err, HasSubstr("holds notes.txt"));
}

TEST(CliAllTargets, OptionsThatPickOneTargetOrNeedThisModeAreRefused) {
  const fs::path dir = scratch_dir("all_targets_refused");
  const fs::path rec = two_movers_recording(dir), out = dir / "out";
  for (const std::string& options :
       {std::string("--tracker robust --all-targets --target other"),
        std::string("--tracker robust --all-targets --background other"),
        std::string("--tracker robust --confirm-hits 2"),
        std::string("--tracker paper --all-targets"),
        std::string("--tracker robust --all-targets --confirm-hits 9")}) {
    const CliRun r = run_cli("run " + quoted(rec) + " " + options + " -o " + quoted(out), dir);
    EXPECT_EQ(r.code, 2) << options;
    EXPECT_EQ(lines(r.err), 1u) << options << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << options;
  }
}

}  // namespace
}  // namespace uavtrack
