#pragma once
// Text for plots: TrueType (DejaVu Sans through FreeType) so labels can say "σ", "µs" or "≤";
// OpenCV's Hershey font (ASCII only) when the font file is missing.
#include <opencv2/core.hpp>
#include <string_view>

namespace uavtrack::plot {

struct TextStyle {
  int px = 14;                                 // pixel height of the em square
  cv::Scalar colour = cv::Scalar(40, 40, 40);  // BGR
  bool bold = false;
};

enum class Align { start, centre, end };  // left/top, centre, right/bottom of the text's box

/// Width and line height (ascent + descent) of one line of UTF-8 text.
cv::Size text_size(std::string_view utf8, const TextStyle& style);

/// Draws one line of text with its box aligned to `anchor`; `vertical` rotates it 90 degrees
/// counter-clockwise (reading bottom to top, as a y-axis label).
void draw_text(cv::Mat& image, std::string_view utf8, cv::Point anchor, const TextStyle& style,
               Align horizontal = Align::start, Align vertical_align = Align::start,
               bool vertical = false);

/// False when the TrueType font could not be loaded and Hershey is in use.
bool truetype_available();

}  // namespace uavtrack::plot
