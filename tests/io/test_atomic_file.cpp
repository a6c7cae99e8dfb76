// Outputs appear whole or not at all.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <vector>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "uavtrack_atomic" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path dir = scratch("write");
  write_text_atomically(dir / "sub" / "a.txt", "first");
  write_text_atomically(dir / "sub" / "a.txt", "second");
  EXPECT_EQ(slurp(dir / "sub" / "a.txt"), "second");
  EXPECT_EQ(entries(dir / "sub"), 1u);
}

TEST(AtomicFile, FailureKeepsTheOldFileAndLeavesNoTemporary) {
  const fs::path dir = scratch("fail");
  write_text_atomically(dir / "a.txt", "old");
  EXPECT_THROW(write_file_atomically(dir / "a.txt",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(dir / "a.txt"), "old");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, TemporarySiblingsAreUniqueAndBeside) {
  const fs::path a = temporary_sibling("/some/dir/out.tum");
  const fs::path b = temporary_sibling("/some/dir/out.tum");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.parent_path(), fs::path("/some/dir"));
  EXPECT_EQ(a.filename().string().rfind("out.tum.partial-", 0), 0u);
}

// "<name>.partial-<pid>-<16 hex digits>": no counter another process could predict.
TEST(AtomicFile, TemporaryNamesAreUnpredictable) {
  const std::string prefix = "out.tum.partial-" + std::to_string(::getpid()) + "-";
  for (int k = 0; k < 3; ++k) {
    const std::string name = temporary_sibling("dir/out.tum").filename().string();
    ASSERT_EQ(name.rfind(prefix, 0), 0u) << name;
    const std::string random = name.substr(prefix.size());
    EXPECT_EQ(random.size(), 16u) << name;
    EXPECT_EQ(random.find_first_not_of("0123456789abcdef"), std::string::npos) << name;
  }
}

// The names the temporaries had (a counter after the pid) are where an attacker plants links:
// neither the file nor the directory writes may follow or reuse what they find there.
TEST(AtomicFile, APlantedLinkOrDirectoryIsNeverWrittenThrough) {
  const fs::path dir = scratch("planted");
  std::ofstream(dir / "victim") << "keep";
  fs::create_directories(dir / "attacker");
  std::ofstream(dir / "attacker" / "planted.txt") << "planted";
  const std::string pid = std::to_string(::getpid());
  for (int n = 0; n < 100; ++n) {
    fs::create_symlink(dir / "victim", dir / ("a.txt.partial-" + pid + "-" + std::to_string(n)));
    fs::create_directory_symlink(dir / "attacker",
                                 dir / ("rec.partial-" + pid + "-" + std::to_string(n)));
  }
  write_text_atomically(dir / "a.txt", "new");
  EXPECT_EQ(slurp(dir / "victim"), "keep");
  EXPECT_EQ(slurp(dir / "a.txt"), "new");
  EXPECT_FALSE(fs::is_symlink(dir / "a.txt"));

  RecordingWriter writer(dir / "rec", RecordingMeta{});
  writer.finish();
  EXPECT_FALSE(fs::exists(dir / "rec" / "planted.txt")) << "an existing staging directory used";
  EXPECT_FALSE(fs::exists(dir / "attacker" / "recording.json"));
}

// A trailing slash names the directory: "rec/" is staged beside rec, not inside it.
TEST(AtomicFile, ATrailingSlashNamesTheDirectory) {
  const fs::path dir = scratch("slash");
  EXPECT_EQ(without_trailing_slash("a/rec/"), fs::path("a/rec"));
  EXPECT_EQ(without_trailing_slash("a/rec//"), fs::path("a/rec"));
  EXPECT_EQ(without_trailing_slash("/"), fs::path("/"));
  const fs::path target = fs::path(dir.string() + "/rec/");
  for (int round = 0; round < 2; ++round) {  // created, then replaced
    const fs::path staged = create_staging_directory(target);
    EXPECT_EQ(staged.parent_path(), dir);
    std::ofstream(staged / "file") << round;
    replace_directory(staged, target);
    EXPECT_EQ(slurp(dir / "rec" / "file"), std::to_string(round));
    EXPECT_EQ(entries(dir), 1u);
  }
  RecordingWriter writer(target, RecordingMeta{});
  writer.finish();
  EXPECT_TRUE(fs::exists(dir / "rec" / "scans.utr"));
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, AFileOutputNamingADirectoryIsAUsageError) {
  const fs::path dir = scratch("file_expected");
  EXPECT_THROW(write_text_atomically(fs::path(dir.string() + "/t/"), "x"), UsageError);
  EXPECT_THROW(write_text_atomically(dir, "x"), UsageError);
  EXPECT_EQ(entries(dir), 0u);
}

// A pid no process has: a child's, once it has been reaped.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

// What a writer killed with SIGKILL leaves (a staging directory, a temporary file, in today's
// form and in the older counter form) goes at the next write into that directory; a live
// process's temporaries and names that only look alike stay.
TEST(AtomicFile, TemporariesOfDeadProcessesAreRemovedByTheNextWrite) {
  const fs::path dir = scratch("stale");
  const std::string dead = std::to_string(dead_pid()), live = std::to_string(::getppid());
  const std::vector<std::string> stale = {"rec.partial-" + dead + "-0123456789abcdef",
                                          "rec.partial-" + dead + "-3",
                                          "a.txt.partial-" + dead + "-fedcba9876543210"};
  const std::vector<std::string> kept = {"rec.partial-" + live + "-0123456789abcdef",
                                         "notes.partial-" + dead + "-final.txt", "rec.partial-x"};
  for (const auto& name : stale) fs::create_directories(dir / name / "scans");
  for (const auto& name : kept) std::ofstream(dir / name) << "x";
  write_text_atomically(dir / "other.txt", "new");
  for (const auto& name : stale) EXPECT_FALSE(fs::exists(dir / name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(dir / name)) << name;
}

TEST(AtomicFile, ReplaceDirectory) {
  const fs::path dir = scratch("dirs");
  fs::create_directories(dir / "staged");
  std::ofstream(dir / "staged" / "new.txt") << "new";
  replace_directory(dir / "staged", dir / "target");
  EXPECT_EQ(slurp(dir / "target" / "new.txt"), "new");

  fs::create_directories(dir / "staged2");
  std::ofstream(dir / "staged2" / "newer.txt") << "newer";
  replace_directory(dir / "staged2", dir / "target");
  EXPECT_EQ(slurp(dir / "target" / "newer.txt"), "newer");
  EXPECT_FALSE(fs::exists(dir / "target" / "new.txt")) << "the old content is gone whole";
  EXPECT_EQ(entries(dir), 1u) << "no staging or moved-aside directory left";
}

// A reader looking at the target while it is replaced over and over must always find a whole
// version of it: moving the old one aside first left a moment with no target at all.
TEST(AtomicFile, ReplaceDirectoryNeverLeavesTheTargetMissing) {
  const fs::path dir = scratch("swap");
  auto stage = [&](int version) {
    const fs::path staged = dir / ("staged" + std::to_string(version));
    fs::create_directories(staged);
    std::ofstream(staged / "version") << version;
    return staged;
  };
  replace_directory(stage(0), dir / "target");
  std::atomic<bool> done{false};
  std::atomic<int> missing{0}, looks{0};
  // The name `target` always names a folder. (A reader that resolved it to the previous
  // folder just before the swap may find that one's file gone once it is removed: a path walk
  // is not atomic, so only the name itself is checked here.)
  std::thread reader([&] {
    while (!done) {
      if (!fs::is_directory(dir / "target")) ++missing;
      ++looks;
    }
  });
  for (int version = 1; version <= 100; ++version)
    replace_directory(stage(version), dir / "target");
  done = true;
  reader.join();
  EXPECT_GT(looks.load(), 0);
  EXPECT_EQ(missing.load(), 0);
  EXPECT_EQ(slurp(dir / "target" / "version"), "100");
  EXPECT_EQ(entries(dir), 1u);
}

}  // namespace
}  // namespace uavtrack
