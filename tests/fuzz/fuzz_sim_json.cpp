// The simulator's JSON inputs: the first byte picks scene, UAV model, waypoint flight or preset
// (which names the shipped scenes, UAVs and trajectories), the rest is the file. Bad input must
// be an InputError or UsageError.
#include <string>

#include "fuzz_support.hpp"
#include "uavtrack/sim/flight.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/sim/scene.hpp"
#include "uavtrack/sim/uav_model.hpp"

UAVTRACK_FUZZ_TARGET(sim_json) {
  using namespace uavtrack;
  if (size < 1) return 0;
  const std::string text(fuzz::as_text(data + 1, size - 1));
  return fuzz::guarded([&] {
    switch (data[0] % 4) {
      case 0:
        (void)sim::parse_scene(text, "fuzz-scene.json");
        break;
      case 1:
        (void)sim::parse_uav_model(text, "fuzz-uav.json");
        break;
      case 2:
        (void)sim::parse_waypoint_flight(text, "fuzz-flight.json");
        break;
      default: {
        const auto preset = fuzz::scratch_dir() / "fuzz-preset.json";
        fuzz::write_file(preset, text);
        (void)sim::prepare_simulation(preset);
      }
    }
  });
}
