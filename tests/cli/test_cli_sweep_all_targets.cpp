// `uavtrack sweep --all-targets`: what it refuses, each as one line and exit code 2 before
// anything is written (its results are the engine's tests', tests/engine/test_sweep_all_targets).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_support.hpp"
#include "engine/synthetic_recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;
using namespace cli_test;
using ::testing::HasSubstr;

TEST(CliSweepAllTargets, AOneTargetRecordingABadConfigKeyAndSingleTargetAxesAreOneLineExit2) {
  const fs::path dir = scratch_dir("sweep_all_targets");
  testing_support::write_synthetic_recording(dir / "one", 1.0, 3);
  { std::ofstream(dir / "bad.json") << R"({"recordings": ["one"], "all_targets": "yes"})"; }
  const std::string out = " -o " + quoted(dir / "out");
  const struct {
    std::string args, says;
  } cases[] = {
      {quoted(dir / "one") + " --all-targets", "one: targets: an all-targets sweep needs"},
      {"--config " + quoted(dir / "bad.json"), "bad.json: all_targets: "},
      {quoted(dir / "one") + " --all-targets --filters kf", "--filters: does not go with"},
      {quoted(dir / "one") + " --all-targets --scans 2,adaptive", "--scans: adaptive N"},
      {quoted(dir / "one") + " --all-targets --trackers paper", "--trackers: 'paper': "},
  };
  for (const auto& c : cases) {
    const CliRun r = run_cli("sweep " + c.args + out, dir);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c.args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.args;
    EXPECT_FALSE(fs::exists(dir / "out" / "sweep.json")) << c.args;
  }
}

}  // namespace
}  // namespace uavtrack
