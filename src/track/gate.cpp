// The search gate (gate.hpp).
#include "gate.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace uavtrack::detail {

double clamp_radius(const GateSize& size, double r) {
  return std::clamp(r, size.radius_m, size.config.max_radius_m);
}

Eigen::Vector3d predicted_velocity(const Filter& filter, double stamp_s) {
  return filter.extrapolate(stamp_s + 1.0) - filter.extrapolate(stamp_s);
}

Gate make_gate(const Filter& filter, const GateSize& size, double stamp_s, std::size_t scans,
               double radius_m) {
  Gate g{filter.extrapolate(stamp_s), static_cast<float>(radius_m), Eigen::Matrix3d::Identity()};
  const GateConfig& c = size.config;
  if (!c.adaptive) return g;
  const Eigen::Matrix3d P = filter.position_covariance(stamp_s);
  const double speed = predicted_velocity(filter, stamp_s).norm();
  const double smear = speed * static_cast<double>(scans) * 0.01 / 2;
  auto radius = [&](double sigma) {
    return clamp_radius(size, size.target_radius_m + c.k_sigma * sigma + smear);
  };
  g.radius = static_cast<float>(radius(std::sqrt(std::max({P(0, 0), P(1, 1), P(2, 2)}))));
  if (!c.per_axis) return g;
  // Each principal axis of P gets the sphere's rule with its own sigma, capped by the sphere
  // searched (an oblique axis's eigenvalue can exceed every diagonal entry).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(P);
  const Eigen::Vector3d semi = eigen.eigenvalues().unaryExpr([&](double lambda) {
    return std::min(radius(std::sqrt(std::max(lambda, 0.0))), static_cast<double>(g.radius));
  });
  g.to_unit = semi.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  g.per_axis = true;
  return g;
}

}  // namespace uavtrack::detail
