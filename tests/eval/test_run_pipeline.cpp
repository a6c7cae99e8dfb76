// The whole run on a recording written to disk: tracking in the sensor frame, evaluation in the
// world frame through the extrinsic, and (when the CLI is built) `uavtrack run` / `uavtrack ape`
// with their outputs and bad-input exits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "track/floor_scene.hpp"
#include "track/synthetic.hpp"
#include "uavtrack/eval/trackable_recording.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;

struct RecordingFixture : testing::Test {
  test::SyntheticTarget target;
  // One folder per test and process: ctest runs the tests of this fixture in parallel.
  fs::path dir = fs::path(testing::TempDir()) /
                 ("uavtrack-eval-pipeline-" +
                  std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
                  std::to_string(::getpid()));
  Eigen::Affine3d sensor_to_world =
      Eigen::Translation3d(5, -3, 1.5) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ());

  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_recording(dir / "rec", true);
  }
  void TearDown() override { fs::remove_all(dir); }

  void write_recording(const fs::path& path, bool with_ground_truth) const {
    RecordingMeta meta;
    meta.sensor_to_world = sensor_to_world.matrix();
    meta.initial_time_s = target.start_s();
    meta.initial_position_world = sensor_to_world * target.centre(target.start_s());
    RecordingWriter writer(path, meta);
    for (const ScanBuffer& scan : target.make()) writer.write_scan(scan.view());
    if (with_ground_truth) {
      Trajectory gt;
      for (int i = 0; i <= target.scans; ++i) {
        const double t = target.start_s() + 0.01 * i;
        gt.push_back(t, sensor_to_world * target.centre(t));
      }
      writer.set_ground_truth(gt);
    }
    writer.finish();
  }

  static int cli(const std::string& args, const fs::path& log) {
    const std::string command =
        std::string(UAVTRACK_CLI_PATH) + " " + args + " >" + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

TEST_F(RecordingFixture, TracksAndEvaluatesInTheWorldFrame) {
  const TrackableRecording rec(Recording::open(dir / "rec"));
  EXPECT_TRUE(rec.start().position_sensor.isApprox(target.centre(target.start_s()), 1e-9));
  EXPECT_EQ(rec.start().stamp_s, rec.recording().meta().initial_time_s);
  std::vector<TrackerConfig> configs(3);
  configs[0].filter = FilterKind::kf;
  configs[1].filter = FilterKind::ekf;
  configs[2].filter = FilterKind::cv;
  const std::vector<TrackedRun> runs = rec.run(configs);
  ASSERT_EQ(runs.size(), configs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string filter = to_string(configs[k].filter);
    const RunEvaluation& e = runs[k].evaluation;
    EXPECT_EQ(runs[k].frames.size(), 150u) << filter;
    EXPECT_EQ(e.ape.matched, 150u) << filter;
    EXPECT_LT(e.ape.mean, 0.2) << filter;
    EXPECT_GT(e.quality.coverage, 0.99) << filter;
    EXPECT_EQ(e.quality.loss_events, 0u);
    EXPECT_DOUBLE_EQ(e.quality.detection_rate, 1.0);
    // In the sensor frame the estimates would be metres off.
    RecordingMeta identity = rec.recording().meta();
    identity.sensor_to_world.setIdentity();
    EXPECT_GT(evaluate_run(runs[k].frames, identity, rec.recording().ground_truth()).ape.mean, 3);
  }
}

TEST_F(RecordingFixture, AShortReplayTracksTheFirstScansOnly) {
  const TrackableRecording rec(Recording::open(dir / "rec"), 20);
  EXPECT_EQ(rec.scans().size(), 20u);
  EXPECT_EQ(rec.scans().front().start_ns, rec.recording().scan(0).start_ns);
}

// `uavtrack run --tracker robust` on a hall whose target is hidden from 3.0 to 4.5 s: the lost
// frames are rows of frames.csv in state `lost` with empty estimate columns, and no line of
// estimate.tum; the other rows are estimate.tum's lines, in order.
TEST_F(RecordingFixture, LostFramesAreRowsWithoutAnEstimateAndNoLineOfTheTum) {
  test::FloorScene scene;
  scene.hidden_from_s = 3.0;
  scene.hidden_to_s = 4.5;
  RecordingMeta meta;
  meta.initial_time_s = scene.start_s();
  meta.initial_position_world = scene.centre_at(scene.start_s());
  const fs::path hall = dir / "hall";
  {
    RecordingWriter writer(hall, meta);
    for (const ScanBuffer& scan : scene.make()) writer.write_scan(scan.view());
    Trajectory gt;
    for (int i = 0; i <= scene.scans; ++i)
      gt.push_back(scene.start_s() + 0.01 * i, scene.centre_at(scene.start_s() + 0.01 * i));
    writer.set_ground_truth(gt);
    writer.finish();
  }
  const fs::path log = dir / "log.txt", out = dir / "out";
  ASSERT_EQ(cli("run " + hall.string() + " --tracker robust -o " + out.string(), log), 0)
      << text(log);
  const Trajectory estimate = read_tum(out / "estimate.tum");
  std::istringstream csv(text(out / "frames.csv"));
  std::string row;
  std::getline(csv, row);  // the header
  std::size_t lost = 0, line = 0;
  while (std::getline(csv, row)) {
    std::vector<std::string> cells;
    std::stringstream fields(row);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 14u) << row;
    if (cells[13] == "lost") {
      ++lost;
      EXPECT_EQ(cells[1] + cells[2] + cells[3] + cells[7], "") << row;
      continue;
    }
    ASSERT_LT(line, estimate.size()) << row;
    EXPECT_NEAR(std::stod(cells[0]), estimate.stamps[line], 1e-6) << row;
    EXPECT_NEAR(std::stod(cells[1]), estimate.positions[line].x(), 1e-6) << row;
    ++line;
  }
  EXPECT_EQ(line, estimate.size());
  // Lost from max_unseen_s (1 s) after the last sight to the re-acquisition after 4.5 s: some
  // 25 frames of 20 ms at least.
  EXPECT_GT(lost, 20u);
}

TEST_F(RecordingFixture, CommandLine) {
  const fs::path log = dir / "log.txt", out = dir / "out";
  const std::string rec = (dir / "rec").string();
  ASSERT_EQ(cli("run " + rec + " --filter kf --scans 5 --sliding -o " + out.string(), log), 0)
      << text(log);
  const Trajectory estimate = read_tum(out / "estimate.tum");
  EXPECT_EQ(estimate.size(), 296u);  // 300 scans, sliding N = 5
  const auto summary = nlohmann::json::parse(text(out / "summary.json"));
  EXPECT_LT(summary["ape"]["mean"].get<double>(), 0.2);
  EXPECT_EQ(summary["config"]["integration"]["scans"], 5);
  EXPECT_TRUE(summary["config"]["integration"]["sliding"].get<bool>());
  const std::string csv = text(out / "frames.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 297);
  EXPECT_EQ(csv.rfind("time_s,est_x,est_y,est_z,gt_x,gt_y,gt_z,error_m,detected,points,", 0), 0u);

  // A config file under the options: the file sets the filter, --scans overrides N.
  const fs::path config = dir / "config.json";
  std::ofstream(config) << R"({"filter": "cv", "integration": {"scans": 10}, "radius_m": 0.6})";
  ASSERT_EQ(
      cli("run " + rec + " --config " + config.string() + " --scans 2 -o " + out.string(), log), 0)
      << text(log);
  const auto again = nlohmann::json::parse(text(out / "summary.json"));
  EXPECT_EQ(again["config"]["filter"], "cv");
  EXPECT_EQ(again["config"]["integration"]["scans"], 2);
  EXPECT_EQ(again["config"]["radius_m"], 0.6);

  // `uavtrack ape` on the run's own output gives the run's APE.
  write_tum(dir / "gt.tum", Recording::open(rec).ground_truth());
  ASSERT_EQ(
      cli("ape " + (dir / "gt.tum").string() + " " + (out / "estimate.tum").string() + " --json",
          log),
      0);
  const auto ape_json = nlohmann::json::parse(text(log));
  EXPECT_DOUBLE_EQ(ape_json["mean"].get<double>(), again["ape"]["mean"].get<double>());
  for (const char* key : {"rmse", "mean", "median", "std", "min", "max", "sse", "matched"})
    EXPECT_TRUE(ape_json.contains(key)) << key;

  // Bad input: one line, exit 2, nothing written.
  const fs::path none = dir / "none";
  auto rejected = [&](const std::string& args, const std::string& says) {
    EXPECT_EQ(cli(args + " -o " + none.string(), log), 2) << args << "\n" << text(log);
    const std::string message = text(log);
    EXPECT_NE(message.find(says), std::string::npos) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_FALSE(fs::exists(none / "summary.json"));
  };
  rejected("run " + rec + " --filter ukf", "unknown filter 'ukf'");
  rejected("run " + rec + " --scans 0", "at least 1");
  std::ofstream(config) << R"({"filter": "kf", "sigma": 1})";
  rejected("run " + rec + " --config " + config.string(), "sigma");
  write_recording(dir / "no-gt", false);
  rejected("run " + (dir / "no-gt").string(), "ground truth");
}

}  // namespace
}  // namespace uavtrack
