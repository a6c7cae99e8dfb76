// The result folder's index of run files seen whole: trusted only while a file is unchanged.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "finished_runs.hpp"

namespace uavtrack::engine {
namespace {

namespace fs = std::filesystem;

struct FinishedRunsTest : ::testing::Test {
  fs::path dir =
      fs::path(::testing::TempDir()) / ("uavtrack-finished-runs-" + std::to_string(::getpid()));
  fs::path run = dir / "runs" / "abc.json";
  void SetUp() override {
    fs::create_directories(dir / "runs");
    fs::create_directories(dir / "timing");
    write(run, R"({"hash":"abc"})");
  }
  void TearDown() override { fs::remove_all(dir); }
  static void write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
};

TEST_F(FinishedRunsTest, ANotedFileIsKnownUntilItChanges) {
  FinishedRuns index(dir);
  EXPECT_FALSE(index.known("abc", run));  // never noted
  index.note("abc", run);
  EXPECT_TRUE(index.known("abc", run));
  EXPECT_FALSE(index.known("abd", run));  // another hash's entry: none
  write(run, R"({"hash":"abc"} )");       // rewritten: its size and times change
  EXPECT_FALSE(index.known("abc", run));
  fs::remove(run);
  EXPECT_FALSE(index.known("abc", run));
}

TEST_F(FinishedRunsTest, SavedAndReadBackByTheNextSweep) {
  {
    FinishedRuns index(dir);
    index.note("abc", run);
    index.save();
  }
  ASSERT_TRUE(fs::exists(dir / "timing" / "finished-runs.txt"));
  FinishedRuns next(dir);
  EXPECT_TRUE(next.known("abc", run));
  // An index that is not one (a truncated or foreign file) trusts nothing.
  write(dir / "timing" / "finished-runs.txt", "garbage\nabc\n\n");
  FinishedRuns broken(dir);
  EXPECT_FALSE(broken.known("abc", run));
}

}  // namespace
}  // namespace uavtrack::engine
