// The robust lane's search gate on a filter alone (gate.hpp): the sphere the filter's sigma and
// the window's smear open, clamped, and the per-axis ellipsoid on the covariance's axes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "gate.hpp"
#include "uavtrack/track/filter.hpp"

namespace uavtrack::detail {
namespace {

// A filter whose motion is a straight line and whose covariance is given: the gate sees only
// extrapolate() and position_covariance().
class LineFilter final : public Filter {
 public:
  LineFilter(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Matrix3d& P)
      : p_(p), v_(v), P_(P) {}
  Eigen::Vector3d predict(double) override { return p_; }
  void update(const Eigen::Vector3d&) override {}
  Eigen::VectorXd state_vector() const override { return p_; }
  void set_state_vector(const Eigen::VectorXd& v) override { p_ = v; }
  Eigen::Vector3d position() const override { return p_; }
  double stamp() const override { return 0; }
  Eigen::Vector3d extrapolate(double t) const override { return p_ + v_ * t; }
  Eigen::Matrix3d position_covariance(double) const override { return P_; }

 private:
  Eigen::Vector3d p_, v_;
  Eigen::Matrix3d P_;
};

const Eigen::Vector3d kGateCentre(6.0, 1.0, 1.5);

GateSize adaptive_gate(bool per_axis) {
  GateSize size;
  size.radius_m = 0.3;
  size.config.adaptive = true;
  size.config.per_axis = per_axis;
  size.target_radius_m = 0.2;
  return size;
}

// 0.3 m along x and y, 0.05 m along z, then turned 30 degrees about x: the tight axis is oblique.
Eigen::Matrix3d oblique_covariance(Eigen::Vector3d& tight, Eigen::Vector3d& loose) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitX()).toRotationMatrix();
  tight = R * Eigen::Vector3d::UnitZ();
  loose = R * Eigen::Vector3d::UnitY();
  return R * Eigen::Vector3d(0.09, 0.09, 0.0025).asDiagonal() * R.transpose();
}

TEST(Gate, ClampsTheRadiusToTheConfiguredRange) {
  const GateSize size = adaptive_gate(false);
  EXPECT_EQ(clamp_radius(size, 0.1), 0.3);
  EXPECT_EQ(clamp_radius(size, 0.7), 0.7);
  EXPECT_EQ(clamp_radius(size, 9.0), 1.5);
  const LineFilter sure(kGateCentre, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 1e-6);
  EXPECT_FLOAT_EQ(make_gate(sure, size, 0.0, 2, 0.3).radius, 0.3f);
  const LineFilter lost(kGateCentre, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 4.0);
  EXPECT_FLOAT_EQ(make_gate(lost, size, 0.0, 2, 0.3).radius, 1.5f);
}

TEST(Gate, IsTheTargetPlusKSigmaOfTheLargestAxisPlusTheSmear) {
  Eigen::Vector3d tight, loose;
  const LineFilter moving(kGateCentre, {4.0, 0, 0}, oblique_covariance(tight, loose));
  const Gate g = make_gate(moving, adaptive_gate(false), 0.5, 10, 0.3);
  EXPECT_TRUE(g.centre.isApprox(kGateCentre + Eigen::Vector3d(2.0, 0, 0)));
  // The largest diagonal entry is 0.09 (x): 0.2 + 3 x 0.3 + 4 m/s x 10 scans x 10 ms / 2.
  EXPECT_NEAR(g.radius, 0.2 + 0.9 + 0.2, 1e-6);
  EXPECT_FALSE(g.per_axis);
  EXPECT_TRUE(g.admits(g.centre + tight * 1.2));  // the sphere: every direction alike
}

TEST(Gate, WithoutAdaptiveIsTheLoopsSearchRadius) {
  GateSize size = adaptive_gate(true);
  size.config.adaptive = false;
  const LineFilter f(kGateCentre, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  const Gate g = make_gate(f, size, 0.0, 50, 0.7);
  EXPECT_FLOAT_EQ(g.radius, 0.7f);
  EXPECT_FALSE(g.per_axis);
}

TEST(Gate, PerAxisRejectsAlongTheTightAxisWhatItTakesAlongTheLooseOne) {
  Eigen::Vector3d tight, loose;
  const LineFilter f(kGateCentre, Eigen::Vector3d::Zero(), oblique_covariance(tight, loose));
  const Gate g = make_gate(f, adaptive_gate(true), 0.0, 2, 0.3);
  ASSERT_TRUE(g.per_axis);
  EXPECT_NEAR(g.radius, 1.1, 1e-6);  // the sphere searched: the loose axis's 0.2 + 3 x 0.3
  // 0.6 m is well inside that sphere; the tight axis's semi-axis is 0.2 + 3 x 0.05 = 0.35 m.
  EXPECT_TRUE(g.admits(g.centre + 0.6 * loose));
  EXPECT_TRUE(g.admits(g.centre - 0.6 * loose));
  EXPECT_FALSE(g.admits(g.centre + 0.6 * tight));
  EXPECT_FALSE(g.admits(g.centre - 0.6 * tight));
  EXPECT_TRUE(g.admits(g.centre + 0.34 * tight));
  EXPECT_FALSE(g.admits(g.centre + 0.36 * tight));
}

TEST(Gate, PerAxisOfAnIsotropicKfIsExactlyTheSphere) {
  TrackerConfig c;
  c.filter = FilterKind::kf;
  const auto kf = make_filter(c, 0.0, kGateCentre);
  const Gate g = make_gate(*kf, adaptive_gate(true), 0.1, 2, 0.3);
  ASSERT_TRUE(g.per_axis);
  const double sigma = std::sqrt(kf->position_covariance(0.1)(0, 0));
  ASSERT_NEAR(g.radius, 0.2 + 3 * sigma, 1e-6);
  ASSERT_GT(g.radius, 0.3);  // not clamped: the sphere is the filter's own
  ASSERT_LT(g.radius, 1.5);
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1),
        Eigen::Vector3d(1, -1, 1).normalized(), Eigen::Vector3d(0.3, 0.9, -0.2).normalized()}) {
    EXPECT_TRUE(g.admits(g.centre + d * (g.radius * (1 - 1e-6))));
    EXPECT_FALSE(g.admits(g.centre + d * (g.radius * (1 + 1e-6))));
  }
}

TEST(Gate, PerAxisOfAnEkfIsTighterVerticallyThanAcross) {
  // At rest the EKF's vertical acceleration noise (1 m/s^2) is a fifth of its horizontal one.
  TrackerConfig c;
  c.filter = FilterKind::ekf;
  const auto ekf = make_filter(c, 0.0, kGateCentre);
  const Eigen::Matrix3d P = ekf->position_covariance(0.5);
  const Gate g = make_gate(*ekf, adaptive_gate(true), 0.5, 2, 0.3);
  ASSERT_TRUE(g.per_axis);
  const double vertical = 0.2 + 3 * std::sqrt(P(2, 2));
  const double d = (vertical + g.radius) / 2;  // beyond the vertical semi-axis, inside the sphere
  ASSERT_LT(vertical, g.radius - 0.1);
  EXPECT_FALSE(g.admits(g.centre + d * Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(g.admits(g.centre + d * Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(g.admits(g.centre + d * Eigen::Vector3d::UnitY()));
}

}  // namespace
}  // namespace uavtrack::detail
