// Calibration from the data, on hand-made tracks (the simulated flights are in
// tests/engine/test_calibration_flights.cpp): the steps, the whole fit, and the refusals.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include "calibration_steps.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/eval/calibration.hpp"

namespace uavtrack {
namespace {

constexpr double kOffset = 1690467000.123;  // Unix time against a device clock

// A figure-eight-like curve (3D) with a varying speed, at time t.
Eigen::Vector3d curve(double t) {
  return {10 + 3 * std::sin(0.7 * t), 2.5 * std::sin(1.4 * t + 0.3 * std::sin(0.5 * t)),
          2 + 0.4 * std::sin(0.9 * t)};
}

Eigen::Affine3d pose() {
  return Eigen::Translation3d(3.5, -6, 1.2) * Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-0.08, Eigen::Vector3d::UnitY());
}

// Track samples at 50 Hz over [1, 21) s in the sensor frame; the ground truth at 100 Hz over
// [0, 22) s + offset in the world frame.
struct HandMade {
  std::vector<TrackSample> track;
  Trajectory gt;
  explicit HandMade(double offset, bool with_outliers = false) {
    for (int k = 0; k < 1000; ++k) {
      const double t = 1 + 0.02 * k;
      Eigen::Vector3d p = curve(t);
      if (with_outliers && k >= 300 && k < 550) p += Eigen::Vector3d(0, 3, 1);  // 5 s on clutter
      track.push_back({t, p});
    }
    for (int k = 0; k < 2200; ++k) {
      const double t = 0.01 * k;
      gt.push_back(t + offset, pose() * curve(t));
    }
  }
};

double rotation_error_deg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d d = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  return Eigen::AngleAxisd(d).angle() * 180 / std::numbers::pi;
}
double translation_error_m(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

TEST(CalibrationSteps, SpeedProfilesCorrelateAtTheOffset) {
  const HandMade data(kOffset);
  std::vector<double> t, gt_t(data.gt.stamps.begin(), data.gt.stamps.end());
  std::vector<Eigen::Vector3d> p, gt_p(data.gt.positions.begin(), data.gt.positions.end());
  for (const auto& s : data.track) t.push_back(s.t), p.push_back(s.p);
  const auto a = detail::speed_profile(t, p, 0.05, 0.25, 0.25);
  const auto b = detail::speed_profile(gt_t, gt_p, 0.05, 0.25, 0.25);
  const auto offsets = detail::coarse_offsets(a, b, 100, 3);
  ASSERT_FALSE(offsets.empty());
  EXPECT_NEAR(offsets.front(), kOffset, 0.05);
}

TEST(CalibrationSteps, TrimmedFitIgnoresOutliers) {
  const HandMade data(0, true);
  const auto pairs = detail::associate_at(data.track, data.gt, 0, 0.25);
  ASSERT_EQ(pairs.sensor.size(), data.track.size());
  const auto fit = detail::trimmed_fit(pairs, 0.1, 1.0);
  ASSERT_TRUE(fit.ok);
  EXPECT_EQ(fit.inliers, 750u);
  EXPECT_LT(fit.rms_m, 1e-6);
  EXPECT_TRUE(fit.alignment.rotation.isApprox(pose().rotation(), 1e-6));
}

TEST(CalibrationSteps, PrincipalSpread) {
  std::vector<Eigen::Vector3d> line;
  for (int k = -50; k <= 50; ++k) line.emplace_back(0.1 * k, 0.05 * k, 7);
  const Eigen::Vector3d s = detail::principal_spread(line);
  EXPECT_NEAR(s(0), std::sqrt(0.0125) * std::sqrt(850.0), 1e-9);
  EXPECT_NEAR(s(1), 0, 1e-6);
}

TEST(Calibration, HandMadeTrackWithOutliers) {
  const HandMade data(kOffset, true);
  const Calibration c = calibrate(data.track, data.gt, "hand-made");
  EXPECT_NEAR(c.clock_offset_s, kOffset, 1e-3);
  EXPECT_LT(rotation_error_deg(c.sensor_to_world, pose().matrix()), 0.01);
  EXPECT_LT(translation_error_m(c.sensor_to_world, pose().matrix()), 0.005);
  EXPECT_NEAR(c.info().inlier_share, 0.75, 0.01);
}

// Noise as the tracker's single measurements have it: 8 cm per axis, independent.
struct Noise {
  std::mt19937 rng{11};  // its sequence is the standard's; normal_distribution's is not
  Eigen::Vector3d operator()() {
    const auto one = [this] {
      double sum = 0;  // 12 uniforms: unit variance, near enough normal
      for (int i = 0; i < 12; ++i) sum += static_cast<double>(rng()) / 4294967296.0;
      return 0.08 * (sum - 6);
    };
    const double x = one(), y = one();
    return {x, y, one()};
  }
};

// `path` (sensor frame) measured with Noise at 50 Hz over [2, 62) s; its ground truth at 100 Hz
// over [0, 64) s + kOffset, through pose().
template <class Path>
std::pair<std::vector<TrackSample>, Trajectory> noisy_flight(Path path) {
  Noise noise;
  std::vector<TrackSample> track;
  Trajectory gt;
  for (int k = 0; k < 3000; ++k) {
    const double t = 2 + 0.02 * k;
    track.push_back({t, path(t) + noise()});
  }
  for (int k = 0; k < 6400; ++k) gt.push_back(0.01 * k + kOffset, pose() * path(0.01 * k));
  return {std::move(track), std::move(gt)};
}

// A slow flight (0.2-0.7 m/s): differenced 0.2 s apart its measured speeds are mostly noise, and
// a wrong offset's fit, loose, keeps every sample within its own threshold; neither may decide.
// Its speed varies, so the offset is determined: a standard error under the goal's 5 ms that
// covers the error made, and a caveat exactly when its 95 % interval is wider than +-5 ms.
TEST(Calibration, NoisyMeasurementsOfASlowFlight) {
  const auto [track, gt] = noisy_flight([](double t) { return curve(0.25 * t); });
  const Calibration c = calibrate(track, gt, "noisy");
  EXPECT_NEAR(c.clock_offset_s, kOffset, 0.005);
  EXPECT_LT(rotation_error_deg(c.sensor_to_world, pose().matrix()), 0.5);
  EXPECT_LT(translation_error_m(c.sensor_to_world, pose().matrix()), 0.05);
  const CalibrationUncertainty& e = c.standard_error;
  EXPECT_GT(e.clock_offset_s, 1e-5);
  EXPECT_LT(e.clock_offset_s, 0.005);
  EXPECT_LT(std::abs(c.clock_offset_s - kOffset), 3 * e.clock_offset_s);
  EXPECT_GT(e.rotation_deg, 1e-4);
  EXPECT_LT(rotation_error_deg(c.sensor_to_world, pose().matrix()), 3 * e.rotation_deg);
  EXPECT_GT(e.translation_m, 1e-5);
  EXPECT_LT(translation_error_m(c.sensor_to_world, pose().matrix()), 3 * e.translation_m);
  EXPECT_EQ(c.caveat.empty(), 2 * e.clock_offset_s <= 0.005) << c.caveat;
}

// Circling at an almost constant 0.3 m/s (as the HolybroStdn flights do): a clock offset is
// then nearly a rotation about the circle's axis, which the transform absorbs. The offset's
// standard error says so, several times the varied flight's, and the result carries a caveat
// (its 95 % interval is wider than +-5 ms) naming what it costs at the flight's speed, rather
// than passing as a 5 ms answer.
TEST(Calibration, ACircleAtConstantSpeedLeavesTheOffsetWeaklyDetermined) {
  const auto circling = [](double t) {
    const double a = 0.1 * t + 0.15 * std::sin(0.2 * t);  // 0.27-0.33 m/s on a 3 m radius
    return Eigen::Vector3d(10 + 3 * std::cos(a), 3 * std::sin(a), 2 + 0.1 * std::sin(0.3 * t));
  };
  const auto [track, gt] = noisy_flight(circling);
  const Calibration c = calibrate(track, gt, "circle");
  const auto [varied_track, varied_gt] = noisy_flight([](double t) { return curve(0.25 * t); });
  const Calibration varied = calibrate(varied_track, varied_gt, "varied");
  EXPECT_GT(c.standard_error.clock_offset_s, 3 * varied.standard_error.clock_offset_s);
  EXPECT_GT(2 * c.standard_error.clock_offset_s, 0.005);
  EXPECT_LT(std::abs(c.clock_offset_s - kOffset), 3 * c.standard_error.clock_offset_s);
  EXPECT_NE(c.caveat.find("the clock offset is determined to +-"), std::string::npos) << c.caveat;
  EXPECT_NE(c.caveat.find("m/s"), std::string::npos) << c.caveat;
}

void expect_refused(const std::vector<TrackSample>& track, const Trajectory& gt,
                    const std::string& why) {
  try {
    calibrate(track, gt, "flight");
    ADD_FAILURE() << "calibrated, expected: " << why;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "calibration");
    EXPECT_NE(e.problem().find(why), std::string::npos) << e.what();
  }
}

TEST(Calibration, RefusesHoverLineAndTooFew) {
  std::vector<TrackSample> hover, line;
  Trajectory gt_hover, gt_line;
  for (int k = 0; k < 1000; ++k) {
    const double t = 0.02 * k;
    const Eigen::Vector3d wobble(0.02 * std::sin(3 * t), 0.02 * std::cos(2 * t), 0.01 * std::sin(t));
    hover.push_back({t, Eigen::Vector3d(10, 0, 2) + wobble});
    const Eigen::Vector3d along(10 + 4 * std::sin(0.5 * t), 0, 2);
    line.push_back({t, along + wobble});
    gt_hover.push_back(t + kOffset, pose() * hover.back().p);
    gt_line.push_back(t + kOffset, pose() * line.back().p);
  }
  expect_refused(hover, gt_hover, "hovers");
  expect_refused(line, gt_line, "along a line");
  expect_refused(std::vector<TrackSample>(line.begin(), line.begin() + 50), gt_line,
                 "only 50 frames");
}

}  // namespace
}  // namespace uavtrack
