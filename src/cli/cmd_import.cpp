// `uavtrack import bag|lvx|pcd`: real data into a recording (docs/importers.md).
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/importers.hpp"

namespace uavtrack::cli {
namespace {

struct CommonOptions {
  std::string input, output, extrinsic, ground_truth;
  std::optional<double> target_size, scan_period;
};

void add_common(CLI::App* sub, CommonOptions& o, const char* input_name, const char* input_help) {
  sub->add_option(input_name, o.input, input_help)->required();
  sub->add_option("-o,--output", o.output, "Recording directory to write")->required();
  sub->add_option("--extrinsic", o.extrinsic,
                  "Sensor-to-world 4x4 transform (JSON or 16 numbers); default identity");
  sub->add_option("--target-size", o.target_size, "Target's largest dimension, m");
  sub->add_option("--scan-period", o.scan_period,
                  "Re-cut frames into scans of this period, s (by per-point time)");
}

ImportSettings settings_of(const CommonOptions& o) {
  ImportSettings s;
  if (o.scan_period) {
    // 0 would silently mean "no re-cut": the range is the importer's.
    if (!(*o.scan_period > 0.0)) throw UsageError("--scan-period: " + scan_period_range());
    s.scan_period_s = *o.scan_period;
  }
  if (!o.extrinsic.empty()) s.sensor_to_world = read_extrinsic(o.extrinsic);
  if (o.target_size) {
    if (!(*o.target_size > 0.0)) throw UsageError("--target-size must be positive");
    s.target_size_m = *o.target_size;
  }
  return s;
}

std::optional<std::filesystem::path> optional_path(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return s;
}

/// Runs an importer and prints its summary; `flags`: the importer's own settings' flags.
template <typename Import>
int run_import(const CommonOptions& o, Import&& import, FlagOfField flags = {}) {
  flags.emplace("scan_period_s", "--scan-period");
  const ImportSummary summary = naming_flags(flags, import);
  std::cout << o.output << ": " << summary.summary() << "\n";
  return 0;
}

CommandRegistration register_import{
    "import", [](CLI::App& app) {
      CLI::App* group = cli::group(app, "import", "Import real data");

      {
        auto* sub = group->add_subcommand("bag",
                                          "A ROS 1 or ROS 2 bag (Livox CustomMsg or PointCloud2, "
                                          "PoseStamped or Odometry ground truth)");
        auto o = std::make_shared<CommonOptions>();
        auto topics = std::make_shared<std::pair<std::string, std::string>>();
        add_common(sub, *o, "BAG",
                   "The .bag file (ROS 1), or a ROS 2 bag directory, .mcap or .db3 file");
        sub->add_option("--lidar-topic", topics->first, "Point cloud topic (default: by type)");
        sub->add_option("--gt-topic", topics->second, "Ground-truth pose topic (default: by type)");
        on_run(sub, [o, topics] {
          BagImportOptions options{topics->first, topics->second, settings_of(*o)};
          return run_import(
              *o,
              [&] {
                return is_rosbag2(o->input) ? import_rosbag2(o->input, o->output, options)
                                            : import_bag(o->input, o->output, options);
              },
              {{"lidar_topic", "--lidar-topic"}, {"gt_topic", "--gt-topic"}});
        });
      }
      {
        auto* sub = group->add_subcommand("lvx", "A Livox LVX v1.1 file");
        auto o = std::make_shared<CommonOptions>();
        auto device = std::make_shared<int>(-1);
        add_common(sub, *o, "LVX", "The .lvx file");
        sub->add_option("--gt", o->ground_truth, "Ground truth (TUM) on the LiDAR's clock");
        sub->add_option("--device", *device, "Keep one device's points (index in the file)");
        on_run(sub, [o, device] {
          LvxImportOptions options{settings_of(*o), optional_path(o->ground_truth), *device};
          return run_import(*o, [&] { return import_lvx(o->input, o->output, options); });
        });
      }
      {
        auto* sub = group->add_subcommand("pcd", "A directory of PCD files, one per frame");
        auto o = std::make_shared<CommonOptions>();
        auto stamps = std::make_shared<std::string>();
        add_common(sub, *o, "DIR", "Directory of .pcd files");
        sub->add_option("--gt", o->ground_truth, "Ground truth (TUM)");
        sub->add_option("--stamps", *stamps,
                        "One stamp (s) per line for the files in name order (default: from names)");
        on_run(sub, [o, stamps] {
          PcdImportOptions options{settings_of(*o), optional_path(o->ground_truth),
                                   optional_path(*stamps)};
          return run_import(*o, [&] { return import_pcd(o->input, o->output, options); });
        });
      }
    }};

}  // namespace
}  // namespace uavtrack::cli
