#pragma once
// The multi-target tracker's view of the scene (multi_target.cpp), apart from its lifecycle: how a
// scan is learned around the live tracks, and which clusters are patches of a surface.
#include <Eigen/Core>
#include <span>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/track/background.hpp"
#include "uavtrack/track/detector.hpp"

namespace uavtrack::detail {

/// Around a target seen at its start, its own sphere and this much are kept from the scene (the
/// robust tracker's guard at its start).
inline constexpr double kAtStartMarginM = 0.2;

/// A live track's position at a scan, whether it rests unseen at its known start, and whether
/// it was seen there and has not left it.
struct TrackGuard {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  bool resting = false;
  bool at_start = false;
};

/// One scan's returns at time `t` into `scene`: nothing within `guard_m` of a track, except
/// around a resting target beyond its own sphere (`own_radius_m`: the floor beside it), which
/// persists into the scene as anywhere else, and around a target seen at its start, where
/// everything beyond its own sphere and 0.2 m is scene at once (the robust tracker's rule, as
/// the floor it sits on: left to persist, its patches were clusters the track walked onto).
/// `at_once`: every other return is scene at once (known starts, the first second), else once
/// it persists (BackgroundModel::observe).
void learn_around_tracks(BackgroundModel& scene, const ScanView& scan, double t,
                         std::span<const TrackGuard> guards, double guard_m, double own_radius_m,
                         bool at_once);

/// A cluster with learned scene just beyond it (3 scene voxels within 0.3 m, or 0.03 m per metre
/// of range, of its points) is a patch of a surface not learned yet: the floor a mover uncovered,
/// a floor or wall seen at a grazing angle where returns are sparse. A tracked patch would keep
/// its surroundings from being learned and walk along the surface. A UAV in the air has none;
/// taking off, it is found once it is that far clear of the floor.
bool in_scene_surface(const Candidate& c, const BackgroundModel& scene, double voxel_m);

/// Of a cluster in_scene_surface: `within` when that scene lies all round it (its voxels' mean
/// offset under half the reach: a patch of the surface itself, as the floor a UAV uncovers),
/// `beside` when on one side (a target above a floor, or against a wall).
enum class SurfaceContact { none, beside, within };
SurfaceContact surface_contact(const Candidate& c, const BackgroundModel& scene, double voxel_m);

}  // namespace uavtrack::detail
