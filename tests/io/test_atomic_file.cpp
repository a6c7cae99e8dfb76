// Outputs appear whole or not at all.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include "uavtrack/io/atomic_file.hpp"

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
