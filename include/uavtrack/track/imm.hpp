#pragma once
// Interacting Multiple Model filter (Blom and Bar-Shalom) over two constant-velocity Kalman
// filters that differ only in their white acceleration: `calm` (hover, cruise) and `manoeuvre`
// (turns, stops, reversals). Per interval the mode probabilities move along a Markov chain; each
// model starts from the mixture of all models weighted by how likely it is to have come from each
// (mixing) and predicts with its own noise; a measurement updates every model and re-weights the
// modes by its likelihood under each. The estimate is the mixture's mean. Each model is the KF's
// (KalmanFilter::transition, process_noise, initial_covariance; position_update.hpp).
#include <Eigen/Core>
#include <array>

#include "uavtrack/track/filter.hpp"
#include "uavtrack/track/kf.hpp"

namespace uavtrack {

/// Its parameters (the object "imm" of a tracker config): IMM of two constant-velocity KFs
/// (KfParams' model) that differ in their white acceleration: `calm` (hover, cruise) and
/// `manoeuvre` (hard turns, stops). The mode is a continuous-time Markov chain with these mean
/// durations, so the switching probability over a frame follows from dt and the same defaults hold
/// at every N.
struct ImmParams {
  double sigma_a_calm = 1.0;       // m/s^2: a quadrotor holding a line or a point against gusts
  double sigma_a_manoeuvre = 8.0;  // m/s^2: tilting 40 deg, g tan(40 deg) = 8.2 m/s^2
  double calm_mean_s = 2.0;        // s, mean time in the calm mode before a manoeuvre
  double manoeuvre_mean_s = 1.0;   // s, mean duration of a manoeuvre
  double sigma_z = 0.1;            // m, as KfParams::sigma_z
  double initial_pos_sigma = 0.1;  // m (the start position is known)
  double initial_vel_sigma = 1.0;  // m/s (starts at rest)
  double initial_calm_prob = 0.5;  // the mode at the start is not known
};

class InteractingMultipleModel final : public Filter {
 public:
  static constexpr int kModes = 2;
  enum Mode { kCalm, kManoeuvre };
  using State = KalmanFilter::State;
  using Matrix = KalmanFilter::Matrix;
  using Probabilities = Eigen::Matrix<double, kModes, 1>;
  using Transition = Eigen::Matrix<double, kModes, kModes>;  // (i, j): P(j next | i now)
  struct Model {
    State x;
    Matrix P;
  };
  using Models = std::array<Model, kModes>;

  InteractingMultipleModel(const ImmParams& params, double stamp_s,
                           const Eigen::Vector3d& position);

  Eigen::Vector3d predict(double stamp_s) override { return predict_scaled(stamp_s, 1.0); }
  Eigen::Vector3d predict_scaled(double stamp_s, double noise_scale) override;
  void update(const Eigen::Vector3d& measurement) override { update_scaled(measurement, 1.0); }
  void update_scaled(const Eigen::Vector3d& measurement, double noise_scale) override;
  Eigen::Vector3d position() const override { return mean().head<3>(); }
  /// Each model's state, then the mode probabilities.
  Eigen::VectorXd state_vector() const override;
  void set_state_vector(const Eigen::VectorXd& v) override;
  double stamp() const override { return stamp_s_; }
  Eigen::Vector3d extrapolate(double stamp_s) const override;
  Eigen::Matrix3d position_covariance(double stamp_s) const override;

  const Probabilities& mode_probabilities() const { return mu_; }
  const Model& model(Mode mode) const { return models_[mode]; }
  /// The mixture's mean and covariance (moment-matched).
  State mean() const;
  Matrix covariance() const;

  /// The mode chain over dt: a continuous-time Markov chain whose modes last calm_mean_s and
  /// manoeuvre_mean_s on average, so T(dt1 + dt2) = T(dt1) T(dt2) and the switching does not
  /// depend on the frame rate.
  static Transition transition(const ImmParams& params, double dt);
  /// sum_i w_i N(x_i, P_i) as one Gaussian: mean sum w_i x_i, covariance sum w_i (P_i + d d^T).
  static Model mixture(const Models& models, const Probabilities& weights);
  static State mixture_mean(const Models& models, const Probabilities& weights);

 private:
  struct Prediction {
    Models models;
    Probabilities mu;
  };
  /// Mixing and each model's prediction over dt (the state unchanged), every model's sigma_a
  /// times noise_scale.
  Prediction predicted(double dt, double noise_scale = 1.0) const;

  ImmParams params_;
  std::array<double, kModes> sigma_a_;
  double stamp_s_;
  Models models_;
  Probabilities mu_;
};

}  // namespace uavtrack
