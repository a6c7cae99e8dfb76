#pragma once
// The TIERS motion-capture CSV (rosbagTimestamp,header,seq,stamp,secs,nsecs,frame_id,pose,
// position,x,y,z): time from secs + nsecs, position only.
#include <cstddef>
#include <filesystem>
#include <string>

#include "uavtrack/io/trajectory.hpp"

namespace uavtrack {

struct MocapOptions {
  double near_duplicate_s = 1e-3;  // rows closer than this to the previous kept row are dropped
  double gap_s = 0.05;             // spacing above this is reported as a gap
  double glitch_speed_mps =
      15.0;  // a single sample implying a faster jump (out and back) is a glitch
};

struct MocapReport {
  std::size_t rows = 0;
  std::size_t kept = 0;
  std::size_t near_duplicates = 0;
  std::size_t glitches = 0;
  std::size_t gaps = 0;
  double longest_gap_s = 0.0;
  std::string summary() const;  // one human-readable line
};

Trajectory read_mocap_csv(const std::filesystem::path& path, const MocapOptions& options = {},
                          MocapReport* report = nullptr);

}  // namespace uavtrack
