#pragma once
// The scan pattern's angles shot after shot at a few multiplications a shot: each of the
// pattern's five oscillations (the loop and the band's four sinusoids) is a unit phasor turned
// by a fixed step per shot, anchored on libm's values at the run's first shot. The angles are
// not beam()'s bits (those would need five libm calls a shot); they are within error_deg() of
// them, a bound derived from the arguments' magnitudes. Good for a decision that holds for every
// angle within that bound (which culling cell a shot falls in), never for a point's coordinates.
#include <array>
#include <cstdint>
#include <vector>

#include "uavtrack/sim/scan_pattern.hpp"

namespace uavtrack::sim {

class PatternSweep {
 public:
  /// The shots first, first + 1, ..., first + count - 1 of `pattern`.
  PatternSweep(const HorizonScanPattern& pattern, std::uint64_t first, std::uint64_t count);

  /// The next shot's approximate angles (degrees, sensor frame, as in Beam).
  void next(double& azimuth_deg, double& elevation_deg) {
    const double loop_cos = phasors_[kLoop].c, loop_sin = phasors_[kLoop].s;
    const double az = amplitude_[kAz0] * phasors_[kAz0].s + amplitude_[kAz1] * phasors_[kAz1].s;
    const double el = amplitude_[kEl0] * phasors_[kEl0].s + amplitude_[kEl1] * phasors_[kEl1].s;
    azimuth_deg = az + amplitude_[kLoop] * loop_cos;
    elevation_deg = el + stack_deg_[laser_] + loop_half_height_deg_ * loop_sin;
    if (++laser_ == stack_deg_.size()) laser_ = 0;
    for (Phasor& p : phasors_) p.turn();
  }
  /// How far next()'s angles may be from beam()'s, each axis.
  double error_deg() const { return error_deg_; }

 private:
  enum Term : std::size_t { kLoop, kEl0, kEl1, kAz0, kAz1, kTerms };
  struct Phasor {
    double c = 1.0, s = 0.0;            // cos, sin of the current argument
    double step_c = 1.0, step_s = 0.0;  // of the argument's step per shot
    void turn() {
      const double nc = c * step_c - s * step_s;
      s = s * step_c + c * step_s;
      c = nc;
    }
  };
  std::array<Phasor, kTerms> phasors_;
  std::array<double, kTerms> amplitude_{};  // the loop's: its half width (azimuth)
  double loop_half_height_deg_ = 0.0;
  std::vector<double> stack_deg_;  // per laser, as beam() adds it
  std::size_t laser_ = 0;
  double error_deg_ = 0.0;
};

}  // namespace uavtrack::sim
