// `uavtrack calibrate REC -o OUT [--json]`: the clock offset and sensor_to_world from the data
// (eval/calibration.hpp), written into a calibrated copy of the recording.
#include <Eigen/Geometry>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "calibrate.hpp"
#include "command.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/track/profile.hpp"

namespace uavtrack::cli {

Calibration calibrate_recording(const std::filesystem::path& input,
                                const std::filesystem::path& output, const std::string& tracker,
                                const std::filesystem::path& shown) {
  const TrackerConfig config = tracker_profile(tracker, sim::default_datasets_dir());
  const TrackableRecording recording(Recording::open(input));
  const Calibration c = calibrate(recording, config);
  write_calibrated(recording.recording(), c, output);
  if (!c.caveat.empty())
    std::cerr << "uavtrack: warning: " << shown.string() << ": calibration: " << c.caveat << "\n";
  return c;
}

std::string describe(const Calibration& c) {
  const Eigen::AngleAxisd r(Eigen::Matrix3d(c.sensor_to_world.topLeftCorner<3, 3>()));
  const Eigen::Vector3d t = c.sensor_to_world.topRightCorner<3, 1>();
  const CalibrationUncertainty& e = c.standard_error;
  char line[480];
  std::snprintf(line, sizeof line,
                "clock offset %.4f s +- %.1f ms, sensor_to_world rotation %.2f deg about (%.3f, "
                "%.3f, %.3f) +- %.2f deg, translation (%.3f, %.3f, %.3f) m +- %.1f cm; residual "
                "RMS %.3f m, %zu of %zu samples inliers",
                c.clock_offset_s, 1e3 * e.clock_offset_s, r.angle() * 180 / std::numbers::pi,
                r.axis().x(), r.axis().y(), r.axis().z(), e.rotation_deg, t.x(), t.y(), t.z(),
                1e2 * e.translation_m, c.residual_rms_m, c.inliers, c.samples);
  return line;
}

namespace {

struct CalibrateOptions {
  std::string recording, output, tracker = "robust";
  bool json = false;
};

nlohmann::json to_json(const Calibration& c, const std::string& output) {
  nlohmann::json j = json_io::write(c.info());
  j["output"] = output;
  j["sensor_to_world"] = json_io::Writer::to_value(c.sensor_to_world);
  j["spread_m"] = json_io::Writer::to_value(c.spread_m);
  if (!c.caveat.empty()) j["caveat"] = c.caveat;
  return j;
}

CommandRegistration register_calibrate{
    "calibrate", [](CLI::App& app) {
      auto* sub = app.add_subcommand(
          "calibrate",
          "Find the clock offset and sensor_to_world from the data: track the UAV in the sensor "
          "frame, align the track with the ground truth");
      auto o = std::make_shared<CalibrateOptions>();
      sub->add_option("REC", o->recording, "Recording: points in the sensor frame, ground truth")
          ->required();
      sub->add_option("-o,--output", o->output, "Calibrated recording to write (replaced)")
          ->required();
      sub->add_option("--tracker", o->tracker,
                      "Tracker profile that acquires the UAV without a start position")
          ->capture_default_str();
      sub->add_flag("--json", o->json, "The result as one JSON object");
      on_run(sub, [o] {
        const Calibration c = calibrate_recording(o->recording, o->output, o->tracker, o->recording);
        if (o->json)
          std::cout << to_json(c, o->output).dump(2) << "\n";
        else
          std::cout << o->output << ": " << describe(c) << "\n";
        return 0;
      });
    }};

}  // namespace
}  // namespace uavtrack::cli
