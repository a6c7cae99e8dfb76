// Calibration on short simulated flights whose points are left in the sensor frame and whose
// ground truth is left in the world frame on a clock 1690467000.123 s ahead (what `export bag`
// then `import bag` gives of a real session): the transform, the offset, and tracking on the
// calibrated recording as on the original.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <span>

#include "engine/calibration_flights.hpp"
#include "uavtrack/eval/calibration.hpp"
#include "uavtrack/eval/preflight.hpp"
#include "uavtrack/track/profile.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;

// How late (> 0, seconds) `samples` are along the path: their error against the ground truth
// (through the true transform) projected on its velocity, least squares.
double lag_along_path(std::span<const TrackSample> samples, const Trajectory& truth,
                      const Eigen::Matrix4d& sensor_to_world) {
  const Eigen::Affine3d to_world(sensor_to_world);
  double error_dot_v = 0, v_dot_v = 0;
  std::size_t k = 0;
  for (const TrackSample& s : samples) {
    while (k + 2 < truth.size() && truth.stamps[k + 1] < s.t) ++k;
    if (k + 2 >= truth.size() || s.t < truth.stamps[k]) continue;
    const double dt = truth.stamps[k + 1] - truth.stamps[k];
    const Eigen::Vector3d v = (truth.positions[k + 1] - truth.positions[k]) / dt;
    const Eigen::Vector3d at = truth.positions[k] + (s.t - truth.stamps[k]) * v;
    error_dot_v += (at - to_world * s.p).dot(v);
    v_dot_v += v.squaredNorm();
  }
  return v_dot_v > 0 ? error_dot_v / v_dot_v : 1e9;
}

// A simulated flight written twice: as simulated, and as an import of its bag would be.
struct SimulatedFlight : testing::Test {
  fs::path dir = fs::path(testing::TempDir()) /
                 ("uavtrack-calibration-" +
                  std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) +
                  "-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }

  void expect_calibrated(const fs::path& original_path) const {
    const TrackerConfig robust = tracker_profile("robust", testing_support::datasets_dir());
    const Recording original = Recording::open(original_path);
    const TrackableRecording imported(
        Recording::open(testing_support::hide_calibration(original, dir / "imported")));
    const std::vector<PreflightProblem> problems = preflight(imported.recording());
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems.front().where, "ground truth");  // the clocks differ
    const Calibration c = calibrate(imported, robust);
    const Eigen::Matrix4d& truth = original.meta().sensor_to_world;
    // The samples are where the UAV was when its returns were taken: the filter's estimates at
    // the window's end trail it through the turns, and the offset with them.
    EXPECT_LT(std::abs(lag_along_path(track_samples(imported, robust), original.ground_truth(),
                                      truth)),
              0.002);
    const Eigen::Matrix3d rotation_error =
        truth.topLeftCorner<3, 3>().transpose() * c.sensor_to_world.topLeftCorner<3, 3>();
    EXPECT_LT(Eigen::AngleAxisd(rotation_error).angle() * 180 / std::numbers::pi, 0.5);
    EXPECT_LT((truth.topRightCorner<3, 1>() - c.sensor_to_world.topRightCorner<3, 1>()).norm(),
              0.05);
    EXPECT_NEAR(c.clock_offset_s, testing_support::kHiddenClockOffset, 0.005);
    EXPECT_GT(c.info().inlier_share, 0.8);

    write_calibrated(imported.recording(), c, dir / "calibrated");
    const Recording calibrated = Recording::open(dir / "calibrated");
    EXPECT_TRUE(preflight(calibrated).empty());
    ASSERT_TRUE(calibrated.meta().calibration);
    EXPECT_EQ(calibrated.meta().calibration->samples, c.samples);
    // The offset's standard error is under the goal and covers the error made, a caveat comes
    // with a 95 % interval wider than +-5 ms, and the file keeps the error.
    const double offset_error = std::abs(c.clock_offset_s - testing_support::kHiddenClockOffset);
    EXPECT_LT(c.standard_error.clock_offset_s, 0.005);
    EXPECT_LT(offset_error, 3 * c.standard_error.clock_offset_s + 0.001);
    ASSERT_TRUE(calibrated.meta().calibration->standard_error);
    EXPECT_EQ(calibrated.meta().calibration->standard_error->clock_offset_s,
              c.standard_error.clock_offset_s);
    EXPECT_EQ(c.caveat.empty(), 2 * c.standard_error.clock_offset_s <= 0.005) << c.caveat;
    EXPECT_NEAR(calibrated.ground_truth().stamps.front(), original.ground_truth().stamps.front(),
                0.005);
    const auto coverage = [&](const fs::path& p) {
      const TrackableRecording rec(Recording::open(p));
      return rec.run(std::span(&robust, 1)).front().evaluation.quality.coverage;
    };
    EXPECT_NEAR(coverage(dir / "calibrated"), coverage(original_path), 0.02);
  }
};

TEST_F(SimulatedFlight, Hall) {
  expect_calibrated(testing_support::simulate_flight(dir, testing_support::kHallFlight, 12.0));
}

TEST_F(SimulatedFlight, OpenField) {
  expect_calibrated(
      testing_support::simulate_flight(dir, testing_support::kOpenFieldFlight, 12.0));
}

}  // namespace
}  // namespace uavtrack
