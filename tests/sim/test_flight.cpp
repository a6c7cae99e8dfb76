#include <gtest/gtest.h>

#include "uavtrack/core/error.hpp"
#include "uavtrack/sim/flight.hpp"
#include "uavtrack/sim/uav_model.hpp"

namespace uavtrack::sim {
namespace {

TEST(Flight, RestToRestSegmentIsMinimumJerk) {
  const Flight flight = parse_waypoint_flight(
      R"({"name": "x", "waypoints": [{"t": 0, "p": [0, 0, 1]}, {"t": 4, "p": [8, 0, 1]}]})",
      "x.json");
  EXPECT_NEAR(flight.state(0.0).position.x(), 0.0, 1e-12);
  EXPECT_NEAR(flight.state(4.0).position.x(), 8.0, 1e-12);
  EXPECT_NEAR(flight.state(2.0).position.x(), 4.0, 1e-12);
  EXPECT_NEAR(flight.state(2.0).velocity.x(), 1.875 * 8.0 / 4.0, 1e-9);  // minimum-jerk peak
  EXPECT_NEAR(flight.state(4.0).velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(flight.state(9.0).position.x(), 8.0, 1e-12);  // hovers after the end
}

TEST(Flight, PositionIsStatesPositionAndMaxSpeedBoundsTheSpeed) {
  const Flight flight = parse_waypoint_flight(
      R"({"name": "x", "waypoints": [{"t": 0, "p": [0, 0, 1]}, {"t": 1.5, "p": [3, 1, 2]},
          {"t": 2, "p": [3.5, -1, 1.5], "a": [4, 0, -2]}, {"t": 5, "p": [-2, 0, 1]}]})",
      "x.json");
  double fastest = 0.0;
  for (int k = -10; k <= 6000; ++k) {
    const double t = k * 1e-3;
    const FlightState s = flight.state(t);
    // The same bits: the simulator's per-shot path takes position(), the ground truth state().
    EXPECT_EQ(flight.position(t), s.position) << t;
    fastest = std::max(fastest, s.velocity.norm());
    ASSERT_LE(s.velocity.norm(), flight.max_speed()) << t;
  }
  EXPECT_GT(fastest, 1.0);
  EXPECT_LT(flight.max_speed(), 4.0 * fastest);  // a bound, but not a useless one
}

TEST(Flight, WaypointErrorsNameTheKey) {
  try {
    parse_waypoint_flight(R"({"waypoints": [{"t": 0, "p": [0, 0, 1]}, {"t": 0, "p": [1, 0, 1]}]})",
                          "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: waypoints[1].t"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_waypoint_flight(
                   R"({"waypoints": [{"t": 0, "p": [0, 0]}, {"t": 1, "p": [1, 0, 1]}]})", "b.json"),
               InputError);
  EXPECT_THROW(parse_waypoint_flight("{not json", "c.json"), InputError);
}

TEST(Flight, RecordedSamplesWithGaps) {
  Trajectory samples;
  for (int i = 0; i <= 100; ++i) samples.push_back(100.0 + i * 0.01, {0.01 * i, 0, 1});
  for (int i = 0; i <= 100; ++i)
    samples.push_back(102.0 + i * 0.01, {1.0 + 0.01 * i, 0, 1});  // 1 s gap
  Placement placement;
  placement.transform.translation() = Eigen::Vector3d(5, 0, 0);
  const Flight flight = flight_from_samples(samples, placement);
  EXPECT_NEAR(flight.start_s(), 0.0, 1e-12);
  EXPECT_NEAR(flight.state(0.5).position.x(), 5.5, 1e-6);
  EXPECT_NEAR(flight.state(0.5).velocity.x(), 1.0, 1e-6);
  EXPECT_TRUE(flight.has_ground_truth(0.5));
  EXPECT_FALSE(flight.has_ground_truth(1.5));  // inside the long gap: flown, but no truth
  EXPECT_TRUE(flight.has_ground_truth(2.5));
  EXPECT_NEAR(flight.state(1.5).position.x(), 6.0, 0.3);  // bridged smoothly
}

TEST(Attitude, ThrustAlongAccelerationPlusGravity) {
  AttitudeConfig config;
  config.yaw_follows_velocity = false;
  config.fixed_yaw_deg = 90.0;
  Eigen::Matrix3d r = multirotor_attitude(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), config);
  EXPECT_NEAR(r.col(2).z(), 1.0, 1e-12);  // hover: level
  EXPECT_NEAR(r.col(0).y(), 1.0, 1e-12);  // facing +y
  // Accelerating at g forward tilts by 45 deg towards the motion.
  r = multirotor_attitude(Eigen::Vector3d::Zero(), Eigen::Vector3d(9.80665, 0, 0), config);
  EXPECT_NEAR(r.col(2).x(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  config.yaw_follows_velocity = true;
  r = multirotor_attitude(Eigen::Vector3d(0, -3, 0), Eigen::Vector3d::Zero(), config);
  EXPECT_LT(r.col(0).y(), -0.99);  // nose along the velocity
}

}  // namespace
}  // namespace uavtrack::sim
