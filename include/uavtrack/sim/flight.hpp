#pragma once
// A UAV flight as a smooth function of time: quintic Hermite segments through knots carrying
// position, velocity and acceleration (a rest-to-rest segment is exactly minimum-jerk). Built
// from waypoints defined as data (datasets/trajectories/*.json) or from a real flight (TUM or
// motion-capture samples) placed in the sensor's view.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "uavtrack/io/trajectory.hpp"

namespace uavtrack::sim {

struct FlightState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

struct Knot {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

class Flight {
 public:
  Flight() = default;
  /// Knots in strictly increasing time; `no_truth` lists intervals without ground truth.
  explicit Flight(std::vector<Knot> knots, std::vector<std::pair<double, double>> no_truth = {});

  /// Before the first knot and after the last the UAV hovers there.
  FlightState state(double t) const;
  /// state(t).position, the same bits, without the derivatives (the simulator asks it per shot).
  Eigen::Vector3d position(double t) const;
  /// An upper bound of the speed at any time (from each segment's coefficients).
  double max_speed() const { return max_speed_; }
  double start_s() const { return knots_.empty() ? 0.0 : knots_.front().t; }
  double end_s() const { return knots_.empty() ? 0.0 : knots_.back().t; }
  bool has_ground_truth(double t) const;
  const std::vector<std::pair<double, double>>& no_truth() const { return no_truth_; }
  const std::vector<Knot>& knots() const { return knots_; }

 private:
  // One segment's quintic in u = (t - t0) / h, power basis: computed once, not per call.
  struct Segment {
    double t0 = 0.0, h = 1.0;
    std::array<Eigen::Vector3d, 6> c;
  };
  // The segment holding t, or none where the UAV hovers at an end knot (`*hover`).
  const Segment* segment_at(double t, const Eigen::Vector3d** hover) const;

  std::vector<Knot> knots_;
  std::vector<std::pair<double, double>> no_truth_;
  std::vector<Segment> segments_;  // segments_[k]: knots k to k + 1
  double max_speed_ = 0.0;
};

/// {"name", "waypoints": [{"t", "p": [x,y,z], "v": [..], "a": [..], "stop": bool}]}, "v", "a"
/// and "stop" optional. Velocities not given come from the neighbours (Catmull-Rom), missing
/// accelerations are zero, the ends are at rest unless given.
Flight parse_waypoint_flight(const std::string& text, const std::filesystem::path& source);
Flight load_waypoint_flight(const std::filesystem::path& path);

/// How a recorded flight is put in front of the simulated sensor.
struct Placement {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // data frame -> world
  double skip_s = 0.0;                                          // start this far into the data
};

struct GapPolicy {
  double bridge_s = 0.25;             // gaps up to this are interpolated and keep ground truth
  double derivative_window_s = 0.05;  // half-width for velocity / acceleration estimates
};

/// From real samples (the first kept sample becomes t = 0). Longer gaps than
/// `gaps.bridge_s` are still flown smoothly but marked as having no ground truth.
Flight flight_from_samples(const Trajectory& samples, const Placement& placement,
                           const GapPolicy& gaps = {});

}  // namespace uavtrack::sim
