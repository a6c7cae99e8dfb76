#pragma once
// Absolute Position Error, identical to evo 1.36 (evo.core.sync.associate_trajectories,
// PoseTrajectory3D.align (Umeyama), metrics.APE(translation_part)).
#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "uavtrack/io/trajectory.hpp"

namespace uavtrack {

struct ApeOptions {
  bool align = false;          // SE(3) Umeyama (Sim(3) with correct_scale)
  bool correct_scale = false;  // without align: scale only
  double t_max_diff = 0.01;    // s, association tolerance
};

struct Association {
  // File-backed (io/scratch_vector.hpp), as the trajectories: one entry per matched pose.
  ScratchVector<std::size_t> ref_index;  // matched pairs in evo's order
  ScratchVector<std::size_t> est_index;
};

/// evo's associate_trajectories: iterate the shorter trajectory, nearest stamp of the longer.
Association associate(const Trajectory& ref, const Trajectory& est, double t_max_diff);

struct Alignment {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
};

/// Umeyama (1991), as evo's geometry.umeyama_alignment; `from` mapped onto `to`.
Alignment umeyama(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to,
                  bool with_scale);

struct ApeStats {
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0, sse = 0;
  std::size_t matched = 0;
  ScratchVector<double> errors;  // per matched pose, association order
  Association association;
  Alignment alignment;
};

/// Throws std::invalid_argument when nothing can be associated.
ApeStats ape(const Trajectory& ref, const Trajectory& est, const ApeOptions& options = {});

}  // namespace uavtrack
