#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <new>
#include <numeric>
#include <optional>
#include <string>

#include "uavtrack/io/scratch_vector.hpp"

namespace uavtrack {
namespace {

// The /proc/self/maps line of the mapping holding `p`, if any.
std::optional<std::string> mapping_of(const void* p) {
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const std::size_t dash = line.find('-');
    const std::uintptr_t from = std::stoull(line.substr(0, dash), nullptr, 16);
    const std::uintptr_t to = std::stoull(line.substr(dash + 1), nullptr, 16);
    if (address >= from && address < to) return line;
  }
  return std::nullopt;
}

bool in_scratch_file(const void* p) {
  const std::optional<std::string> line = mapping_of(p);
  return line && line->find("uavtrack-scratch-") != std::string::npos &&
         line->find("(deleted)") != std::string::npos;
}

constexpr std::size_t kLarge = 4 * scratch::kMinFileBytes / sizeof(std::uint64_t);

// A limit of this process (RLIMIT_FSIZE: the largest file it may write, a full disk's effect on
// posix_fallocate), restored at the end of the scope.
class ScopedLimit {
 public:
  ScopedLimit(int resource, rlim_t soft) : resource_(resource) {
    getrlimit(resource_, &saved_);
    rlimit limit = saved_;
    limit.rlim_cur = soft;
    setrlimit(resource_, &limit);
  }
  ~ScopedLimit() { setrlimit(resource_, &saved_); }
  ScopedLimit(const ScopedLimit&) = delete;
  ScopedLimit& operator=(const ScopedLimit&) = delete;

 private:
  int resource_;
  rlimit saved_{};
};

// A file too large for RLIMIT_FSIZE raises SIGXFSZ, which would end the process; the write (here
// posix_fallocate) is to fail with EFBIG instead, as on a full disk.
class FullDisk {
 public:
  FullDisk() : previous_(std::signal(SIGXFSZ, SIG_IGN)) {}
  ~FullDisk() { std::signal(SIGXFSZ, previous_); }
  FullDisk(const FullDisk&) = delete;
  FullDisk& operator=(const FullDisk&) = delete;

 private:
  void (*previous_)(int);
  ScopedLimit no_file_space_{RLIMIT_FSIZE, 4096};
};

TEST(ScratchVector, LargeStorageIsMappedFromAnUnlinkedTemporaryFile) {
  ScratchVector<std::uint64_t> v(kLarge, 7);
  EXPECT_TRUE(in_scratch_file(v.data())) << mapping_of(v.data()).value_or("unmapped");
  EXPECT_TRUE(in_scratch_file(&v.back()));
}

TEST(ScratchVector, SmallStorageComesFromTheHeap) {
  const ScratchVector<std::uint64_t> v(16, 1);
  EXPECT_FALSE(in_scratch_file(v.data()));
}

TEST(ScratchVector, GrowsPastTheHeapIntoFilesKeepingEveryElement) {
  ScratchVector<std::uint64_t> v;
  for (std::uint64_t k = 0; k < 4 * kLarge; ++k) v.push_back(k * k);
  ASSERT_EQ(v.size(), 4 * kLarge);
  EXPECT_TRUE(in_scratch_file(v.data()));
  for (std::uint64_t k = 0; k < v.size(); ++k) ASSERT_EQ(v[k], k * k) << k;
  const ScratchVector<std::uint64_t> copy = v;  // a copy has storage of its own
  EXPECT_NE(copy.data(), v.data());
  EXPECT_EQ(copy, v);
  const std::uint64_t* storage = v.data();
  const ScratchVector<std::uint64_t> moved = std::move(v);  // a move keeps the storage
  EXPECT_EQ(moved.data(), storage);
  EXPECT_EQ(moved, copy);
}

TEST(ScratchVector, OverAlignedElementsAreAligned) {
  struct alignas(64) Line {
    double value;
  };
  for (const std::size_t n : {std::size_t{3}, kLarge}) {
    const ScratchVector<Line> v(n, Line{2.5});
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % 64, 0u) << n;
    EXPECT_EQ(v.back().value, 2.5);
  }
}

TEST(ScratchVector, AFullDiskFallsBackToAnonymousMemory) {
  const FullDisk full;
  ScratchVector<std::uint64_t> v(kLarge);
  std::iota(v.begin(), v.end(), std::uint64_t{0});
  EXPECT_FALSE(in_scratch_file(v.data())) << mapping_of(v.data()).value_or("unmapped");
  EXPECT_EQ(v.back(), kLarge - 1);
}

TEST(ScratchVector, NoTemporaryDirectoryFallsBackToAnonymousMemory) {
  const char* saved = std::getenv("TMPDIR");
  const std::optional<std::string> previous =
      saved ? std::optional<std::string>(saved) : std::nullopt;
  setenv("TMPDIR", "/nonexistent/uavtrack-scratch-test", 1);
  ScratchVector<std::uint64_t> v(kLarge, 3);
  if (previous)
    setenv("TMPDIR", previous->c_str(), 1);
  else
    unsetenv("TMPDIR");
  EXPECT_FALSE(in_scratch_file(v.data()));
  EXPECT_EQ(v.front() + v.back(), 6u);
}

TEST(ScratchVector, NeitherFileNorMemoryThrowsBadAlloc) {
  const FullDisk full;
  // 256 TiB: more than a process's address space (47 bits on x86-64), so the anonymous
  // fallback fails too. Not with RLIMIT_AS: the sanitizers' shadow memory needs terabytes of it.
  ScratchVector<std::uint64_t> v;
  EXPECT_THROW(v.reserve((std::size_t{1} << 48) / sizeof(std::uint64_t)), std::bad_alloc);
  EXPECT_TRUE(v.empty());
}

}  // namespace
}  // namespace uavtrack
