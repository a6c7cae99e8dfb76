#pragma once
// Synthetic scans and byte-level file surgery for the recording tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/recording.hpp"
#include "utr_format.hpp"

namespace uavtrack::testing_support {

namespace fs = std::filesystem;

/// A fresh, empty directory under the test temp dir, unique per test.
inline fs::path fresh_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "uavtrack_io" /
                       (std::string(info->test_suite_name()) + "." + info->name()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

/// Scan k of a deterministic synthetic recording: every column gets varied bit patterns.
inline ScanBuffer synthetic_scan(std::size_t k, std::size_t points, int lasers = 6) {
  std::mt19937 rng(static_cast<unsigned>(1000 + k));
  std::uniform_real_distribution<float> coordinate(-260.0f, 260.0f);
  ScanBuffer scan;
  scan.start_ns = 1'690'000'000'000'000'000 + static_cast<std::int64_t>(k) * 10'000'000;
  for (std::size_t i = 0; i < points; ++i) {
    PointRecord p;
    p.x = coordinate(rng);
    p.y = coordinate(rng);
    p.z = i % 7 == 0 ? -0.0f : coordinate(rng);
    p.reflectivity = static_cast<std::uint8_t>(rng());
    p.tag = static_cast<std::uint8_t>(rng());
    p.line = static_cast<std::uint8_t>(rng() % lasers);
    p.offset_ns = static_cast<std::uint32_t>(rng() % 10'000'000);
    scan.push_back(p);
  }
  return scan;
}

inline RecordingMeta test_meta() {
  RecordingMeta meta;
  meta.sensor.parameters = {{"range_noise_m", 0.02}};
  meta.sensor_to_world(0, 3) = 1.5;
  meta.sensor_to_world(2, 3) = 0.25;
  meta.initial_time_s = 1690000000.0;
  meta.initial_position_world = {3.0, 4.5, 1.25};
  meta.provenance = {{"simulator", "test"}, {"seed", 7}};
  meta.notes = "unit test";
  return meta;
}

/// Writes `scans` synthetic scans of `points` points each to `dir`.
inline void write_recording(const fs::path& dir, std::size_t scans, std::size_t points,
                            const Trajectory& ground_truth = {}) {
  RecordingWriter writer(dir, test_meta());
  for (std::size_t k = 0; k < scans; ++k) writer.write_scan(synthetic_scan(k, points).view());
  if (!ground_truth.empty()) writer.set_ground_truth(ground_truth);
  writer.finish();
}

inline std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
}

template <class T>
T get(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

template <class T>
void put(std::string& bytes, std::size_t offset, const T& value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

/// Offsets into a scans.utr file written by write_recording (all blocks the same size).
struct Layout {
  std::size_t points;
  std::size_t block_bytes() const { return 64 + utr::PayloadLayout(points).total; }
  std::size_t block(std::size_t k) const { return 64 + k * block_bytes(); }
  std::size_t payload(std::size_t k) const { return block(k) + 64; }
};

/// Recomputes the checksums a forger would: block header k's payload and header checksums.
inline void reseal_block(std::string& bytes, std::size_t block_offset) {
  auto header = get<utr::BlockHeader>(bytes, block_offset);
  const std::size_t payload = block_offset + 64;
  const std::size_t payload_bytes = utr::PayloadLayout(header.points).total;
  if (payload + payload_bytes <= bytes.size())
    header.payload_checksum = utr::hash(bytes.data() + payload, payload_bytes);
  header.checksum = utr::header_checksum(header);
  put(bytes, block_offset, header);
}

/// Recomputes the index and footer checksums from the bytes as they are.
inline void reseal_index(std::string& bytes) {
  const std::size_t footer_at = bytes.size() - 32;
  const auto footer = get<utr::Footer>(bytes, footer_at);
  const auto index = get<utr::IndexHeader>(bytes, footer.index_offset);
  const std::size_t entries = 16 + index.count * 24;
  put(bytes, footer.index_offset + entries, utr::hash(bytes.data() + footer.index_offset, entries));
  put(bytes, bytes.size() - 8,
      utr::hash(bytes.data() + footer.index_offset, bytes.size() - 8 - footer.index_offset));
}

/// The InputError message of opening `dir` (fails the test if it opens).
inline std::string open_error(const fs::path& dir, Verify verify = Verify::all) {
  try {
    Recording::open(dir, verify);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "Recording::open(" << dir << ") did not throw";
  return {};
}

}  // namespace uavtrack::testing_support
