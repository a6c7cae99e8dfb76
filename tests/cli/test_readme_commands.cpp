// The README's "Using it" block, run as it is written: parsed out of README.md and run by the
// shell line by line (set -e), so the README cannot drift from the CLI (its first line once
// failed: `-o rec/` with a trailing slash). Only what must be is substituted, each below with its
// reason; every substituted text must be found, so a README edit that changes one fails here
// instead of silently running something else.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;
using cli_test::slurp;

// The ```sh block after the heading "## Using it".
std::string using_it_block() {
  const std::string readme = slurp(fs::path(UAVTRACK_SOURCE_DIR) / "README.md");
  const std::size_t heading = readme.find("\n## Using it\n");
  if (heading == std::string::npos) return "";
  const std::size_t start = readme.find("```sh\n", heading);
  if (start == std::string::npos) return "";
  const std::size_t body = start + 6;
  return readme.substr(body, readme.find("```", body) - body);
}

struct Substitution {
  std::string text, replacement;
};

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Readme, UsingItRunsAsWritten) {
  std::string block = using_it_block();
  ASSERT_FALSE(block.empty()) << "README.md: no ```sh block under \"## Using it\"";
  const std::string cli = UAVTRACK_CLI_PATH;
  const std::vector<Substitution> substitutions = {
      // The binary of this build, wherever its tree is (the README assumes build/ of a clone).
      {"B=build/uavtrack", "B='" + cli + "'"},
      // The preset's 90 s flight takes minutes to simulate and track; 1 s (100 scans) keeps
      // every later line meaningful (N up to 50) and the test a few seconds.
      {"simulate --preset open-field-paper -o rec/",
       "simulate --preset open-field-paper --duration 1 -o rec/"},
      // The two-UAV preset's 69 s likewise; 5 s still holds both targets' starts and the
      // multi-target tracker's learning of the scene (3 s), so the all-targets sweep tracks.
      {"-side-by-side -o rec-2uav/", "-side-by-side --duration 5 -o rec-2uav/"},
      // "Any tracker's TUM output": the one `run` wrote two lines earlier.
      {"eval rec/ their-estimate.tum", "eval rec/ out/estimate.tum"},
      // Every backend makes the grid 510 runs and 121 timed groups (11 CPU s of the test's ~20);
      // brute force alone keeps every other axis as written. Each backend is the sweep tests'
      // and the search tests' to check (tests/engine, tests/search).
      {"--sliding --backends all -o sweep/", "--sliding --backends brute -o sweep/"},
      // Every target at once over 3 N x 2 modes: 6 multi-target runs, 2.4 CPU s; one keeps the
      // line's meaning (the engine's tests check every cell, tests/engine).
      {"--all-targets --scans 2,5,10 --sliding -o sweep-mot/", "--all-targets --scans 5 -o sweep-mot/"},
  };
  for (const Substitution& s : substitutions) {
    const std::size_t at = block.find(s.text);
    ASSERT_NE(at, std::string::npos) << "README.md's \"Using it\" no longer holds: " << s.text;
    block.replace(at, s.text.size(), s.replacement);
  }

  const fs::path dir = fs::path(::testing::TempDir()) / "uavtrack_readme";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The bags the README imports are the user's own; here they are made by the CLI itself: a
  // ROS 2 bag (MCAP) by `export bag`, named flight.bag as a file (import bag tells the formats
  // by their content) and inside rosbag2_dir/ as a bag directory.
  const std::string q = "'" + cli + "'";
  ASSERT_EQ(
      shell("cd '" + dir.string() + "' && " + q +
            " simulate --preset open-field-paper --duration 0.5 -q -o bag-source >prepare.log "
            "2>&1 && " +
            q +
            " export bag bag-source -o flight.bag >>prepare.log 2>&1 && mkdir rosbag2_dir && "
            "cp flight.bag rosbag2_dir/flight.mcap"),
      0)
      << slurp(dir / "prepare.log");

  std::ofstream(dir / "using-it.sh") << "set -ex\n" << block;
  const int code = shell("cd '" + dir.string() + "' && sh using-it.sh >using-it.log 2>&1");
  ASSERT_EQ(code, 0) << block << "\n--- output:\n" << slurp(dir / "using-it.log");
  for (const char* output : {"rec/scans.utr", "pattern.png", "pattern.pcd", "out/estimate.tum",
                             "out-robust/estimate.tum", "out-authors/estimate.tum",
                             "out-cv/estimate.tum", "sweep/sweep.json", "reports/mine/report.md",
                             "rec-real/scans.utr", "rec-ros2/scans.utr", "replay.mcap"})
    EXPECT_TRUE(fs::exists(dir / output)) << output;
  EXPECT_FALSE(fs::is_empty(dir / "clouds"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uavtrack
