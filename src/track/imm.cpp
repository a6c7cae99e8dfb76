// IMM of constant-velocity Kalman filters (see imm.hpp).
#include "uavtrack/track/imm.hpp"

#include <cmath>
#include <stdexcept>

#include "uavtrack/track/filter_registry.hpp"
#include "uavtrack/track/position_update.hpp"

namespace uavtrack {

template <class V, json_io::Either<ImmParams> S>
void fields(V& v, S& imm) {
  using json_io::positive;
  v("sigma_a_calm", imm.sigma_a_calm, positive);
  v("sigma_a_manoeuvre", imm.sigma_a_manoeuvre, positive);
  v("calm_mean_s", imm.calm_mean_s, positive);
  v("manoeuvre_mean_s", imm.manoeuvre_mean_s, positive);
  v("sigma_z", imm.sigma_z, positive);
  v("initial_pos_sigma", imm.initial_pos_sigma, positive);
  v("initial_vel_sigma", imm.initial_vel_sigma, positive);
  v("initial_calm_prob", imm.initial_calm_prob, json_io::within(0.0, 1.0));
}
namespace {

KfParams model_params(const ImmParams& p, double sigma_a) {
  return {.sigma_a = sigma_a,
          .sigma_z = p.sigma_z,
          .initial_pos_sigma = p.initial_pos_sigma,
          .initial_vel_sigma = p.initial_vel_sigma};
}

}  // namespace

InteractingMultipleModel::InteractingMultipleModel(const ImmParams& params, double stamp_s,
                                                   const Eigen::Vector3d& position)
    : params_(params), sigma_a_{params.sigma_a_calm, params.sigma_a_manoeuvre}, stamp_s_(stamp_s) {
  for (int m = 0; m < kModes; ++m) {
    models_[m].x << position, Eigen::Vector3d::Zero();
    models_[m].P = KalmanFilter::initial_covariance(model_params(params, sigma_a_[m]));
  }
  mu_ << params.initial_calm_prob, 1 - params.initial_calm_prob;
}

InteractingMultipleModel::Transition InteractingMultipleModel::transition(const ImmParams& p,
                                                                          double dt) {
  // The two-state chain with rates a (calm -> manoeuvre) and b (back): exp(generator dt) =
  // stationary + exp(-(a + b) dt) (I - stationary), so T(dt1 + dt2) = T(dt1) T(dt2).
  const double a = 1 / p.calm_mean_s, b = 1 / p.manoeuvre_mean_s;
  const double moved = -std::expm1(-(a + b) * dt) / (a + b);
  Transition T;
  T << 1 - a * moved, a * moved, b * moved, 1 - b * moved;
  return T;
}

InteractingMultipleModel::State InteractingMultipleModel::mixture_mean(const Models& models,
                                                                       const Probabilities& w) {
  State x = State::Zero();
  for (int i = 0; i < kModes; ++i) x += w[i] * models[i].x;
  return x;
}

InteractingMultipleModel::Model InteractingMultipleModel::mixture(const Models& models,
                                                                  const Probabilities& w) {
  Model out{mixture_mean(models, w), Matrix::Zero()};
  for (int i = 0; i < kModes; ++i) {
    const State d = models[i].x - out.x;
    out.P += w[i] * (models[i].P + d * d.transpose());
  }
  return out;
}

InteractingMultipleModel::Prediction InteractingMultipleModel::predicted(double dt,
                                                                         double noise_scale) const {
  const Transition T = transition(params_, dt);
  Prediction out;
  out.mu = T.transpose() * mu_;  // the modes' probabilities before the next measurement
  const Matrix F = KalmanFilter::transition(dt);
  for (int j = 0; j < kModes; ++j) {
    // P(mode i now | mode j next); a mode nothing can reach (dt = 0, probability 0) is unmixed.
    Model start = models_[j];
    if (out.mu[j] > 0) start = mixture(models_, T.col(j).cwiseProduct(mu_) / out.mu[j]);
    out.models[j].x = F * start.x;
    out.models[j].P =
        F * start.P * F.transpose() + KalmanFilter::process_noise(sigma_a_[j] * noise_scale, dt);
  }
  return out;
}

Eigen::Vector3d InteractingMultipleModel::predict_scaled(double stamp_s, double noise_scale) {
  const double dt = stamp_s - stamp_s_;
  if (dt < 0) throw std::logic_error("InteractingMultipleModel::predict: stamp goes back in time");
  Prediction p = predicted(dt, noise_scale);
  models_ = p.models;
  mu_ = p.mu;
  stamp_s_ = stamp_s;
  return position();
}

void InteractingMultipleModel::update_scaled(const Eigen::Vector3d& z, double noise_scale) {
  const double sigma_z = params_.sigma_z * noise_scale;
  Probabilities log_weight;
  for (int m = 0; m < kModes; ++m) {
    log_weight[m] =
        std::log(mu_[m]) + position_log_likelihood(models_[m].x, models_[m].P, z, sigma_z);
    position_update(models_[m].x, models_[m].P, z, sigma_z);
  }
  // Normalised in the log domain: far from a model the likelihoods underflow to 0.
  const Probabilities w = (log_weight.array() - log_weight.maxCoeff()).exp();
  mu_ = w / w.sum();
}

Eigen::VectorXd InteractingMultipleModel::state_vector() const {
  Eigen::VectorXd v(kModes * 6 + kModes);
  for (int m = 0; m < kModes; ++m) v.segment<6>(6 * m) = models_[m].x;
  v.tail<kModes>() = mu_;
  return v;
}

void InteractingMultipleModel::set_state_vector(const Eigen::VectorXd& v) {
  for (int m = 0; m < kModes; ++m) models_[m].x = v.segment<6>(6 * m);
  mu_ = v.tail<kModes>();
}

InteractingMultipleModel::State InteractingMultipleModel::mean() const {
  return mixture_mean(models_, mu_);
}

InteractingMultipleModel::Matrix InteractingMultipleModel::covariance() const {
  return mixture(models_, mu_).P;
}

Eigen::Vector3d InteractingMultipleModel::extrapolate(double stamp_s) const {
  // Every model moves at constant velocity and mixing keeps the overall mean, so the mixture's
  // prediction is the constant-velocity motion of its mean.
  const State x = mean();
  return x.head<3>() + x.tail<3>() * (stamp_s - stamp_s_);
}

Eigen::Matrix3d InteractingMultipleModel::position_covariance(double stamp_s) const {
  const Prediction p = predicted(stamp_s - stamp_s_);
  return mixture(p.models, p.mu).P.topLeftCorner<3, 3>();
}

extern const FilterEntry kImmFilter{
    FilterKind::imm,
    "imm",
    "interacting multiple models: a calm and a manoeuvring constant-velocity KF",
    [](const FilterParams& p, double stamp_s, const Eigen::Vector3d& position) {
      return std::unique_ptr<Filter>(
          new InteractingMultipleModel(p.get<ImmParams>(), stamp_s, position));
    },
    [](const FilterParams& p) { return p.get<ImmParams>().sigma_z; },
    [] { return own_params<ImmParams>("imm", FilterKind::imm, ParamsWritten::always); }};

}  // namespace uavtrack
