// `uavtrack sim pattern`: the simulated Horizon's scan pattern over a span, as a picture, a PCD
// and the statistics of the real sensor's table; `uavtrack sim hits`: points per scan on each
// UAV model against distance.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/pcd.hpp"
#include "uavtrack/plot/plot.hpp"
#include "uavtrack/sim/pattern_stats.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/sim/simulator.hpp"
#include "uavtrack/sim/target_hits.hpp"

namespace uavtrack::cli {
namespace {

namespace fs = std::filesystem;

struct PatternOptions {
  double span_s = 0.1, start_s = 0.0, radius_m = 10.0;
  std::string png, pcd;
  std::uint64_t seed = 1;
};

void render_pattern(const std::vector<sim::Beam>& beams, const PatternOptions& o,
                    const fs::path& path) {
  plot::Figure figure(1500, 640);
  plot::Axes axes(figure, cv::Rect(0, 0, 1500, 640));
  char title[160];
  std::snprintf(title, sizeof title,
                "Simulated Livox Horizon: %.0f ms from t = %.3f s (%zu points, colour = laser)",
                o.span_s * 1e3, o.start_s, beams.size());
  axes.title(title)
      .x_label("azimuth (deg, positive to the left)")
      .y_label("elevation (deg)")
      .x_range({-45.0, 45.0})
      .y_range({-15.5, 15.5})
      .reserve_right(150);
  axes.draw_frame();
  // The nominal field of view.
  const std::vector<double> fx = {-40.85, 40.85, 40.85, -40.85, -40.85};
  const std::vector<double> fy = {-12.55, -12.55, 12.55, 12.55, -12.55};
  axes.line(fx, fy, {plot::palette::kGrey, 1.0, plot::Marker::none, 0, true});
  const double radius = beams.size() > 60000 ? 0.6 : beams.size() > 10000 ? 0.9 : 1.3;
  std::vector<plot::Axes::LegendEntry> legend;
  for (int laser = 0; laser < 6; ++laser) {
    std::vector<double> xs, ys;
    for (const sim::Beam& b : beams)
      if (b.laser == laser) {
        xs.push_back(b.azimuth_deg);
        ys.push_back(b.elevation_deg);
      }
    const plot::LineStyle style{plot::category_colour(static_cast<std::size_t>(laser)), 1.0,
                                plot::Marker::circle, radius};
    axes.markers(xs, ys, style);
    plot::LineStyle swatch = style;
    swatch.marker_px = 4;
    legend.push_back({"laser " + std::to_string(laser), swatch, false});
  }
  legend.push_back({"nominal FoV", {plot::palette::kGrey, 1.0, plot::Marker::none, 0, true}});
  axes.legend(legend, plot::Axes::Corner::outside_right);
  const std::vector<unsigned char> png = figure.png();
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  });
}

int run_pattern(const PatternOptions& o) {
  if (!(o.span_s > 0.0) || o.span_s > 10.0) throw UsageError("--span must be within (0, 10] s");
  if (o.start_s < 0.0) throw UsageError("--start must be >= 0");
  const sim::HorizonScanPattern pattern;
  const std::vector<sim::Beam> beams = pattern.beams(o.start_s, o.span_s);
  std::cout << sim::format_pattern_stats(sim::pattern_statistics(beams));
  if (!o.png.empty()) {
    render_pattern(beams, o, o.png);
    std::cout << o.png << ": written\n";
  }
  if (!o.pcd.empty()) {
    // Cast against a sphere around the sensor: every shot returns, in acquisition order.
    sim::World world;
    world.scene = sim::sphere_scene(o.radius_m, 0.5);
    sim::SimulationConfig config;
    config.seed = o.seed;
    config.duration_s = o.start_s + o.span_s + 0.01;
    config.returns.false_alarm_rate = 0.0;
    const sim::Simulator simulator(world, config);
    ScanBuffer points;
    simulator.points(pattern.index_at(o.start_s), beams.size(), points);
    write_file_atomically(
        o.pcd, [&](std::ostream& out) { write_pcd(out, points.view(), PcdEncoding::ascii); });
    std::cout << o.pcd << ": " << points.size() << " points (sphere of " << o.radius_m << " m)\n";
  }
  return 0;
}

struct HitsOptions {
  std::vector<std::string> uavs = {"holybro-x500", "autel-evo", "dji-tello"};
  std::vector<double> distances = {2, 5, 10, 20};
  double duration_s = 2.0;
};

int run_hits(const HitsOptions& o) {
  const fs::path datasets = sim::default_datasets_dir();
  std::cout << "| UAV | distance (m) | points / scan (mean) | scans with a hit | max / scan | "
               "points / 100 ms |\n|---|---|---|---|---|---|\n";
  for (const std::string& name : o.uavs) {
    const fs::path file =
        name.ends_with(".json") ? fs::path(name) : datasets / "uavs" / (name + ".json");
    const sim::UavModel uav = sim::load_uav_model(file);
    for (double d : o.distances) {
      const sim::TargetHits h = sim::measure_target_hits(uav, d, o.duration_s);
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %.0f | %.1f | %.0f %% | %zu | %.0f |\n",
                    uav.name.c_str(), d, h.mean_per_scan, 100.0 * h.scans_with_hits, h.max_per_scan,
                    h.mean_per_100ms);
      std::cout << line;
    }
  }
  return 0;
}

CommandRegistration register_sim_pattern{
    "sim", [](CLI::App& app) {
      CLI::App* group = cli::group(app, "sim", "The Horizon simulator's own views");
      {
        auto* sub =
            group->add_subcommand("pattern", "The scan pattern of a span: statistics, PNG, PCD");
        auto o = std::make_shared<PatternOptions>();
        sub->add_option("--span", o->span_s, "Seconds of pattern (e.g. 0.01, 0.1, 0.5)")
            ->required();
        sub->add_option("--start", o->start_s, "Start time in the stream (s)");
        sub->add_option("--png", o->png, "Azimuth/elevation picture to write (colour = laser)")
            ->check(file_to_write());
        sub->add_option("--pcd", o->pcd,
                        "ASCII PCD of the span cast against a sphere (sensor frame)")
            ->check(file_to_write());
        sub->add_option("--radius", o->radius_m, "Radius of that sphere (m)")
            ->check(CLI::Range(1.0, 200.0));
        sub->add_option("--seed", o->seed, "Noise seed for the PCD");
        on_run(sub, [o] { return run_pattern(*o); });
      }
      {
        auto* sub =
            group->add_subcommand("hits", "Points per scan on each UAV model against distance");
        auto o = std::make_shared<HitsOptions>();
        sub->add_option("--uav", o->uavs, "UAV model names or files");
        sub->add_option("--distance", o->distances, "Distances (m)");
        sub->add_option("--duration", o->duration_s, "Seconds simulated per distance")
            ->check(CLI::PositiveNumber);
        on_run(sub, [o] { return run_hits(*o); });
      }
    }};

}  // namespace
}  // namespace uavtrack::cli
