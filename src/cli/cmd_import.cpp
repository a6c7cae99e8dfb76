// `uavtrack import bag|lvx|pcd`: real data into a recording (docs/importers.md).
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "calibrate.hpp"
#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/progress.hpp"
#include "uavtrack/eval/preflight.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/importers.hpp"

namespace uavtrack::cli {
namespace {

struct CommonOptions {
  std::string input, output, extrinsic, ground_truth;
  std::optional<double> target_size, scan_period;
  bool calibrate = false;
};

void add_common(CLI::App* sub, CommonOptions& o, const char* input_name, const char* input_help,
                bool output_required = true) {
  sub->add_option(input_name, o.input, input_help)->required();
  auto* output = sub->add_option("-o,--output", o.output, "Recording directory to write");
  if (output_required) output->required();
  sub->add_option("--extrinsic", o.extrinsic,
                  "Sensor-to-world 4x4 transform (JSON or 16 numbers); default identity");
  sub->add_option("--target-size", o.target_size, "Target's largest dimension, m");
  sub->add_option("--scan-period", o.scan_period,
                  "Re-cut frames into scans of this period, s (by per-point time)");
  sub->add_flag("--calibrate", o.calibrate,
                "Find the ground truth's clock offset and sensor_to_world from the data "
                "(uavtrack calibrate) instead of taking them as given");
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

constexpr std::uint64_t kMiB = 1 << 20;

/// A bar with ETA on stderr, in MiB of the bag read, when stderr is a terminal (as a sweep's);
/// none otherwise: logs and pipes get only the summary line.
class ImportBar {
 public:
  static std::shared_ptr<ImportBar> if_terminal() {
    return ::isatty(2) ? std::make_shared<ImportBar>() : nullptr;
  }
  void update(std::uint64_t done, std::uint64_t total) {
    const auto total_mib = static_cast<std::size_t>((total + kMiB - 1) / kMiB);
    if (total_mib != total_) {  // the total is known at the first call
      bar_.set_label("import (MiB)", total_mib);
      total_ = total_mib;
      done_ = 0;
    }
    const auto done_mib = static_cast<std::size_t>(done / kMiB);
    if (done_mib > done_) bar_.advance(done_mib - done_);
    done_ = std::max(done_, done_mib);
  }
  void finish() { bar_.finish(); }

 private:
  engine::Progress bar_{std::cerr, engine::ProgressMode::bar, "import (MiB)", 0};
  std::size_t total_ = 0, done_ = 0;
};

// What would make tracking on the imported recording meaningless, as warnings.
void warn_before_tracking(const std::filesystem::path& output) {
  for (const PreflightProblem& p : preflight(Recording::open(output, Verify::lazy)))
    std::cerr << "uavtrack: warning: " << output.string() << ": " << p.where << ": " << p.what
              << "\n";
}

/// Runs an importer and prints its summary; `flags`: the importer's own settings' flags.
/// `import(path)` writes the recording to `path`. With --calibrate it is written beside the
/// output first, then calibrated into the output.
template <typename Import>
int run_import(const CommonOptions& o, Import&& import, FlagOfField flags = {}) {
  flags.emplace("scan_period_s", "--scan-period");
  if (!o.calibrate) {
    const ImportSummary summary = naming_flags(flags, [&] { return import(o.output); });
    std::cout << o.output << ": " << summary.summary() << "\n";
    warn_before_tracking(o.output);
    return 0;
  }
  const std::filesystem::path staged = temporary_sibling(o.output);
  try {
    const ImportSummary summary = naming_flags(flags, [&] { return import(staged); });
    std::cout << o.output << ": " << summary.summary() << "\n";
    const Calibration c = calibrate_recording(staged, o.output, "robust", o.output);
    std::cout << o.output << ": " << describe(c) << "\n";
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(staged, ignored);
    throw;
  }
  std::filesystem::remove_all(staged);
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
        auto list = std::make_shared<bool>(false);
        // -o is required unless --list: checked when run, since CLI11 cannot say "unless".
        add_common(sub, *o, "BAG",
                   "The .bag file (ROS 1), or a ROS 2 bag directory, .mcap or .db3 file", false);
        sub->add_option("--lidar-topic", topics->first, "Point cloud topic (default: by type)");
        sub->add_option("--gt-topic", topics->second, "Ground-truth pose topic (default: by type)");
        auto targets = std::make_shared<std::vector<std::string>>();
        sub->add_option("--target-topic", *targets,
                        "Another mover's ground-truth pose topic, a target of its own "
                        "(repeatable; --gt-topic's stays the scored one)");
        sub->add_flag("--list", *list,
                      "Print each topic's type, message count, rate and time range from the "
                      "bag's index, and import nothing");
        on_run(sub, [o, topics, targets, list] {
          if (*list) {
            std::cout << format_bag_topics(is_rosbag2(o->input) ? list_rosbag2(o->input)
                                                                : list_bag(o->input));
            return 0;
          }
          if (o->output.empty()) throw UsageError("--output is required (or --list)");
          BagImportOptions options{topics->first, topics->second, settings_of(*o), {}, *targets};
          const std::shared_ptr<ImportBar> bar = ImportBar::if_terminal();
          if (bar)
            options.progress = [bar](std::uint64_t done, std::uint64_t total) {
              bar->update(done, total);
            };
          return run_import(*o,
                            [&](const std::filesystem::path& out) {
                              const ImportSummary s = is_rosbag2(o->input)
                                                          ? import_rosbag2(o->input, out, options)
                                                          : import_bag(o->input, out, options);
                              if (bar) bar->finish();  // before the summary line
                              return s;
                            },
                            {{"lidar_topic", "--lidar-topic"},
                             {"gt_topic", "--gt-topic"},
                             {"target_topics", "--target-topic"}});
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
          return run_import(*o, [&](const std::filesystem::path& out) {
            return import_lvx(o->input, out, options);
          });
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
          return run_import(*o, [&](const std::filesystem::path& out) {
            return import_pcd(o->input, out, options);
          });
        });
      }
    }};

}  // namespace
}  // namespace uavtrack::cli
