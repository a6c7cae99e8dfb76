#pragma once
// PNG files of the figures, through libpng's simplified API rather than OpenCV's imgcodecs:
// imgcodecs links GDAL and with it about 120 more shared libraries, which cost every uavtrack
// process (and every test that starts one) 0.15 s of dynamic loading before main.
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace uavtrack::plot {

/// `image` (8-bit, 3 channels, BGR: a Figure's) as PNG bytes. std::runtime_error if libpng
/// refuses it.
std::vector<unsigned char> encode_png(const cv::Mat& image);

/// The PNG file at `path` as an 8-bit BGR image; empty when it is missing or not a PNG.
cv::Mat read_png(const std::filesystem::path& path);

}  // namespace uavtrack::plot
