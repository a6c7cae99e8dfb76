#include "uavtrack/plot/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace uavtrack::plot {

Colour Colour::mixed(Colour o, double t) const {
  auto mix = [t](unsigned char a, unsigned char b) {
    return static_cast<unsigned char>(std::lround(a + (b - a) * t));
  };
  return {mix(r, o.r), mix(g, o.g), mix(b, o.b)};
}

Colour category_colour(std::size_t k) {
  using namespace palette;
  static constexpr std::array kCycle{kBlue,   kVermillion, kGreen, kOrange,
                                     kPurple, kSky,        kBlack, kYellow};
  return kCycle[k % kCycle.size()];
}

Colour viridis(double t) {
  // Nine samples of matplotlib's viridis, interpolated linearly.
  static constexpr std::array<Colour, 9> kStops{{{68, 1, 84},
                                                 {71, 44, 122},
                                                 {59, 81, 139},
                                                 {44, 113, 142},
                                                 {33, 144, 141},
                                                 {39, 173, 129},
                                                 {92, 200, 99},
                                                 {170, 220, 50},
                                                 {253, 231, 37}}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(t), kStops.size() - 2);
  return kStops[i].mixed(kStops[i + 1], t - static_cast<double>(i));
}

}  // namespace uavtrack::plot
