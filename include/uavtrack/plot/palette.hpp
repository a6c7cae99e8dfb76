#pragma once
// Colours: Okabe & Ito's colour-blind-safe set for categories, viridis for values.
#include <opencv2/core.hpp>

namespace uavtrack::plot {

struct Colour {
  unsigned char r = 0, g = 0, b = 0;
  cv::Scalar bgr() const { return cv::Scalar(b, g, r); }
  Colour mixed(Colour other, double t) const;  // t = 0: this, 1: other
  Colour lighter(double t) const { return mixed({255, 255, 255}, t); }
};

namespace palette {
inline constexpr Colour kBlack{0, 0, 0};
inline constexpr Colour kOrange{230, 159, 0};
inline constexpr Colour kSky{86, 180, 233};
inline constexpr Colour kGreen{0, 158, 115};
inline constexpr Colour kYellow{240, 228, 66};
inline constexpr Colour kBlue{0, 114, 178};
inline constexpr Colour kVermillion{213, 94, 0};
inline constexpr Colour kPurple{204, 121, 167};
inline constexpr Colour kGrey{120, 120, 120};
inline constexpr Colour kInk{40, 40, 40};
}  // namespace palette

/// The k-th categorical colour (cycling through eight).
Colour category_colour(std::size_t k);
/// Viridis at t in [0, 1] (clamped).
Colour viridis(double t);

}  // namespace uavtrack::plot
