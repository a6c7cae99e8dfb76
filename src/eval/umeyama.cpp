// evo.core.geometry.umeyama_alignment (Umeyama 1991, eqs. 34-43), step for step.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <limits>
#include <stdexcept>

#include "uavtrack/eval/ape.hpp"

namespace uavtrack {

Alignment umeyama(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to,
                  bool with_scale) {
  if (from.size() != to.size() || from.empty())
    throw std::invalid_argument("umeyama: need two equally long, non-empty point sets");
  const auto n = static_cast<double>(from.size());
  Eigen::Vector3d mean_x = Eigen::Vector3d::Zero(), mean_y = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    mean_x += from[i];
    mean_y += to[i];
  }
  mean_x /= n;
  mean_y /= n;

  double sigma_x = 0;  // eq. 36
  Eigen::Matrix3d outer_sum = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    sigma_x += (from[i] - mean_x).squaredNorm();
    outer_sum += (to[i] - mean_y) * (from[i] - mean_x).transpose();
  }
  sigma_x /= n;
  const Eigen::Matrix3d cov_xy = outer_sum / n;  // eq. 38

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov_xy, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();
  const int rank = (d.array() > std::numeric_limits<double>::epsilon()).count();
  if (rank < 2)
    throw std::invalid_argument("umeyama: degenerate covariance rank, alignment is not possible");

  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();  // eq. 43: a right-handed rotation
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;

  Alignment a;
  a.rotation = svd.matrixU() * S * svd.matrixV().transpose();           // eq. 40
  a.scale = with_scale ? (d.asDiagonal() * S).trace() / sigma_x : 1.0;  // eq. 42
  a.translation = mean_y - a.scale * (a.rotation * mean_x);             // eq. 41
  return a;
}

}  // namespace uavtrack
