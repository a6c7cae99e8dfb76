#pragma once
// The measurement update every filter here shares: the measurement is the position, the first
// three state components (H = [I 0]), with isotropic noise sigma_z. S and K are blocks of P, so
// no product with H is formed; the Joseph form keeps P symmetric positive definite under
// rounding.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace uavtrack {

template <int N>
void position_update(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& P,
                     const Eigen::Vector3d& z, double sigma_z) {
  const double r = sigma_z * sigma_z;
  const Eigen::Matrix3d S = P.template topLeftCorner<3, 3>() + r * Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, N, 3> K = P.template leftCols<3>() * S.inverse();
  x += K * (z - x.template head<3>());
  Eigen::Matrix<double, N, N> I_KH = Eigen::Matrix<double, N, N>::Identity();
  I_KH.template leftCols<3>() -= K;
  P = I_KH * P * I_KH.transpose() + r * K * K.transpose();
}

/// log N(z; x_p, S), S = P_pp + sigma_z^2 I: how well the state predicted the measurement (the
/// IMM weighs its modes by it). Evaluated before position_update.
template <int N>
double position_log_likelihood(const Eigen::Matrix<double, N, 1>& x,
                               const Eigen::Matrix<double, N, N>& P, const Eigen::Vector3d& z,
                               double sigma_z) {
  const Eigen::Matrix3d S =
      P.template topLeftCorner<3, 3>() + sigma_z * sigma_z * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d nu = z - x.template head<3>();
  const double mahalanobis2 = nu.dot(S.inverse() * nu);
  return -0.5 * (mahalanobis2 + std::log(S.determinant()) + 3 * std::log(2 * std::numbers::pi));
}

}  // namespace uavtrack
