#pragma once
// Trajectories in TUM form (evo's rules): stamp in seconds, position in metres, unit quaternion.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/io/scratch_vector.hpp"

namespace uavtrack {

/// The largest |coordinate| of a world position (TUM files, ground truth, a recording's initial
/// position): 10 000 km holds every Earth-fixed frame (ECEF, UTM northings up to 1e7 m), and
/// sums of squares of errors over a billion poses stay finite.
inline constexpr double kMaxWorldCoordinateM = 1e7;
/// The largest |stamp| in seconds: the recording format's clock, 2^62 ns.
inline constexpr double kMaxStampS = 4611686018.427387904;

struct Trajectory {
  // File-backed (io/scratch_vector.hpp): a ground truth or an estimate is as long as its recording.
  ScratchVector<double> stamps;  // seconds, strictly increasing
  ScratchVector<Eigen::Vector3d> positions;
  ScratchVector<Eigen::Quaterniond> orientations;  // unit; identity where unknown

  std::size_t size() const { return stamps.size(); }
  bool empty() const { return stamps.empty(); }
  void push_back(double stamp, const Eigen::Vector3d& position,
                 const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity()) {
    stamps.push_back(stamp);
    positions.push_back(position);
    orientations.push_back(orientation);
  }
};

/// Parses TUM text: `t tx ty tz qx qy qz qw`, single spaces, `#` comment lines, strictly
/// increasing stamps within kMaxStampS, positions within kMaxWorldCoordinateM, unit quaternions
/// (|q| within 1e-3 of 1, then normalised).
/// Throws InputError naming `source` and the line.
Trajectory parse_tum(std::string_view text, const std::filesystem::path& source);
Trajectory read_tum(const std::filesystem::path& path);

/// Full precision (shortest round-trip form), so evo reads back the very same doubles.
std::string format_tum(const Trajectory& trajectory);
void write_tum(const std::filesystem::path& path, const Trajectory& trajectory);  // atomically
/// The same rows, streamed row by row (a long estimate's text is never held whole); a pose
/// format_tum rejects throws after the rows before it were written.
void write_tum(std::ostream& out, const Trajectory& trajectory);

}  // namespace uavtrack
