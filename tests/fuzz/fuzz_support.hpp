#pragma once
// Shared by the libFuzzer targets: the one exception a parser may throw on bad input is
// InputError (UsageError for options); anything else escaping is a bug and aborts the run.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/importers.hpp"
#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack::fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

/// Every harness of the replay binary, by name (the corpus directory's name).
inline std::map<std::string, Target>& targets() {
  static std::map<std::string, Target> all;
  return all;
}

inline bool register_target(const char* name, Target target) {
  targets().emplace(name, target);
  return true;
}

/// The registered harness called `name`, or nullptr after printing the known names to stderr.
inline Target find_target(const char* program, const char* name) {
  const auto found = targets().find(name);
  if (found != targets().end()) return found->second;
  std::fprintf(stderr, "%s: unknown fuzz target '%s'; known:", program, name);
  for (const auto& [known, harness] : targets()) std::fprintf(stderr, " %s", known.c_str());
  std::fprintf(stderr, "\n");
  return nullptr;
}

}  // namespace uavtrack::fuzz

// A harness is written once, as `UAVTRACK_FUZZ_TARGET(name) { ... data, size ... }`, and registers
// under its name (its corpus directory's). Every harness is linked into one libFuzzer binary
// (tests/fuzz/libfuzzer_entry.cpp: UAVTRACK_FUZZ_TARGET=name picks the harness) and one corpus
// replay binary (tests/fuzz/replay/): two links per build tree instead of two per harness.
#define UAVTRACK_FUZZ_TARGET(name)                                             \
  static int uavtrack_fuzz_##name(const std::uint8_t* data, std::size_t size); \
  [[maybe_unused]] static const bool uavtrack_fuzz_registered_##name =         \
      uavtrack::fuzz::register_target(#name, uavtrack_fuzz_##name);            \
  static int uavtrack_fuzz_##name(const std::uint8_t* data, std::size_t size)

namespace uavtrack::fuzz {

template <class F>
int guarded(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const UsageError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

/// A decoded cloud's start is a time after 1970 and before 2038 (ROS 2's Time.sec is an int32:
/// -1 read as unsigned was a recording in 2106); anything else aborts the run.
inline void check_stamp(const CloudMessage& cloud) {
  constexpr std::int64_t kLast = (std::int64_t{1} << 31) * 1'000'000'000;
  if (cloud.scan.start_ns >= kLast) {
    std::fprintf(stderr, "decoded a stamp past 2038: %lld ns\n",
                 static_cast<long long>(cloud.scan.start_ns));
    std::abort();
  }
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A private directory for this process, for parsers that read files; in memory when possible
/// (outputs are fsynced, which a disk would make the bottleneck of a fuzz run).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    auto d = base / ("uavtrack-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Splits the input at the first NUL: (before, after). No NUL: (all, empty).
inline std::pair<std::string_view, std::string_view> split_at_nul(std::string_view s) {
  const std::size_t nul = s.find('\0');
  if (nul == std::string_view::npos) return {s, {}};
  return {s.substr(0, nul), s.substr(nul + 1)};
}

/// Bag import options picked by the input's low size bits (re-cut into 10 ms scans,
/// --lidar-topic, --gt-topic), so a mutation that changes the size reaches every choice.
inline BagImportOptions bag_options(std::size_t size) {
  BagImportOptions options;
  options.settings.scan_period_s = size % 2 == 1 ? 0.01 : 0.0;
  if (size % 4 >= 2) options.lidar_topic = "/livox/lidar";
  if (size % 8 >= 4) options.gt_topic = "/mocap/pose";
  return options;
}

/// The importers' real back end (reordering, re-cutting into scans, range checks, the writer)
/// behind a fuzzed parser, so importers.cpp and recut.cpp run under the fuzzer too.
class ImportSink {
 public:
  ImportSink(std::string_view source_bytes, bool recut) {
    write_file(source_, source_bytes);
    ImportSettings settings;
    settings.scan_period_s = recut ? 0.01 : 0.0;
    import_.emplace(scratch_dir() / "imported", source_, settings);
  }
  void operator()(ScanBuffer&& frame, std::size_t dropped, const std::string& where) {
    import_->add_frame(std::move(frame), dropped, where);
  }
  void finish() { (void)import_->finish({{"importer", "fuzz"}}); }

 private:
  std::filesystem::path source_ = scratch_dir() / "source";
  std::optional<RecordingImport> import_;
};

}  // namespace uavtrack::fuzz
