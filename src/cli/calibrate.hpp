#pragma once
// `uavtrack calibrate` and `import bag --calibrate` share this step.
#include <filesystem>
#include <string>

#include "uavtrack/eval/calibration.hpp"

namespace uavtrack::cli {

/// Calibrates the recording at `input` with the tracker profile `tracker` and writes the
/// calibrated recording to `output` (atomically); InputError when the data cannot determine it.
/// A caveat (Calibration::caveat) is printed to stderr as a warning naming `shown` (the input
/// unless it is a staged copy).
Calibration calibrate_recording(const std::filesystem::path& input,
                                const std::filesystem::path& output, const std::string& tracker,
                                const std::filesystem::path& shown);

/// One line: the offset, the transform's rotation (axis-angle, degrees) and translation, each
/// with its standard error, the residual and the inliers.
std::string describe(const Calibration& c);

}  // namespace uavtrack::cli
