#include "uavtrack/sim/pattern_sweep.hpp"

#include <cmath>
#include <numbers>

#include "uavtrack/core/units.hpp"

namespace uavtrack::sim {

namespace {

constexpr double kRound = 0x1.0p-53;  // unit roundoff of a double
constexpr double kTwoPiSweep = 2.0 * std::numbers::pi;

}  // namespace

PatternSweep::PatternSweep(const HorizonScanPattern& pattern, std::uint64_t first,
                           std::uint64_t count) {
  const ScanPatternConfig& c = pattern.config();
  // As beam() computes them: the angular rates and phases, and the time of the first shot.
  const std::array<double, kTerms> rate = {
      kTwoPiSweep * c.loop_frequency_hz, kTwoPiSweep * c.band_elevation[0].frequency_hz,
      kTwoPiSweep * c.band_elevation[1].frequency_hz, kTwoPiSweep * c.band_azimuth[0].frequency_hz,
      kTwoPiSweep * c.band_azimuth[1].frequency_hz};
  const std::array<double, kTerms> phase = {
      0.0, c.band_elevation[0].phase_deg * kDegToRad, c.band_elevation[1].phase_deg * kDegToRad,
      c.band_azimuth[0].phase_deg * kDegToRad, c.band_azimuth[1].phase_deg * kDegToRad};
  amplitude_ = {c.loop_half_width_deg, c.band_elevation[0].amplitude_deg,
                c.band_elevation[1].amplitude_deg, c.band_azimuth[0].amplitude_deg,
                c.band_azimuth[1].amplitude_deg};
  loop_half_height_deg_ = c.loop_half_height_deg;
  for (int laser = 0; laser < c.lasers; ++laser)
    stack_deg_.push_back((laser - 0.5 * (c.lasers - 1)) * c.laser_spacing_deg);
  laser_ = static_cast<std::size_t>(first % static_cast<std::uint64_t>(c.lasers));

  const double t0 = pattern.time_s(first) + c.phase_offset_s;
  const double period = pattern.point_period_s();
  // The largest |t| of the run, for the rounding of beam()'s arguments.
  const double t_max = std::abs(pattern.time_s(first + count)) + std::abs(c.phase_offset_s) + period;
  const auto steps = static_cast<double>(count);
  double error_az = 0.0, error_el = 0.0;
  for (std::size_t k = 0; k < kTerms; ++k) {
    Phasor& p = phasors_[k];
    const double argument = rate[k] * t0 + phase[k];
    p.c = std::cos(argument);
    p.s = std::sin(argument);
    const double step = rate[k] * period;
    p.step_c = std::cos(step);
    p.step_s = std::sin(step);
    // beam()'s argument at any shot of the run is within `argument_error` of the exact
    // rate * (i * period + offset) + phase (its time's and its own roundings), libm's values
    // within 2 roundoffs of the exact sine; both apply to the anchor and to beam()'s value.
    // Each turn adds the step's libm and argument rounding and the products' rounding.
    const double argument_error = 8.0 * kRound * (std::abs(rate[k]) * t_max + std::abs(phase[k]));
    const double per_turn = 12.0 * kRound + kRound * std::abs(step);
    const double component = 2.0 * (argument_error + 2.0 * kRound) + steps * per_turn;
    (k == kEl0 || k == kEl1 ? error_el : error_az) += std::abs(amplitude_[k]) * component;
    if (k == kLoop) error_el += std::abs(loop_half_height_deg_) * component;
  }
  // The sums' own rounding, on angles of at most `magnitude` degrees; then a factor 2 to spare.
  double magnitude = std::abs(loop_half_height_deg_) + std::abs(stack_deg_.front());
  for (const double a : amplitude_) magnitude += std::abs(a);
  error_deg_ = 2.0 * (std::max(error_az, error_el) + 16.0 * kRound * magnitude) + 1e-12;
}

}  // namespace uavtrack::sim
