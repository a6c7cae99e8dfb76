// The built `uavtrack` binary on recordings and mocap CSVs: exit codes, one-line errors, no
// partial output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/cli_support.hpp"
#include "engine/synthetic_recording.hpp"
#include "engine/calibration_flights.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;
using namespace cli_test;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(CliInfo, SummarisesARecordingAsJson) {
  const fs::path dir = scratch_dir("info_json");
  const CliRun r = run_cli("info --json '" + small_recording(dir).string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("scans"), 10);
  EXPECT_EQ(j.at("points"), 510);
  EXPECT_NEAR(j.at("duration_s").get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(j.at("point_rate_hz").get<double>(), 5100.0, 1e-6);
  EXPECT_NEAR(j.at("scan_period_s").at("mean").get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(j.at("scan_period_s").at("std").get<double>(), 0.0, 1e-9);
  // Poses at 1.00..1.05 s cover [1.00, 1.07] of [1.00, 1.10].
  EXPECT_NEAR(j.at("ground_truth").at("coverage").get<double>(), 0.7, 1e-9);
  EXPECT_EQ(j.at("extents_m").at("x"), nlohmann::json::array({1.0, 50.0}));
  EXPECT_EQ(j.at("extents_m").at("z"), nlohmann::json::array({0.0, 4.5}));
  EXPECT_EQ(j.at("points_without_return"), 10);
  EXPECT_EQ(j.at("meta").at("sensor").at("model"), "livox-horizon");
}

TEST(CliInfo, TextSummary) {
  const fs::path dir = scratch_dir("info_text");
  const CliRun r = run_cli("info '" + small_recording(dir).string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("scans         10\n"));
  EXPECT_THAT(r.out, HasSubstr("70.0% of the recording"));
  EXPECT_THAT(r.out, HasSubstr("x [1.000, 50.000]"));
}

TEST(CliInfo, CorruptRecordingExitsTwoWithOneLine) {
  const fs::path dir = scratch_dir("info_corrupt");
  const fs::path rec = small_recording(dir);
  std::string bytes = slurp(rec / "scans.utr");
  bytes[64 + 64 + 3] ^= 0x10;  // a payload byte of scan 0
  std::ofstream(rec / "scans.utr", std::ios::binary | std::ios::trunc) << bytes;
  const CliRun r = run_cli("info '" + rec.string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "uavtrack: " + (rec / "scans.utr").string() +
                       ": byte 128: scan 0: payload checksum mismatch\n");
}

TEST(CliImportMocap, WritesTumAndSummary) {
  const fs::path dir = scratch_dir("mocap");
  std::ofstream(dir / "in.csv") << "secs,nsecs,x,y,z\n10,0,1,2,3\n10,10000000,1,2,3.01\n";
  const CliRun r = run_cli(
      "import mocap '" + (dir / "in.csv").string() + "' -o '" + (dir / "out.tum").string() + "'",
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 rows, 2 poses kept"));
  EXPECT_EQ(slurp(dir / "out.tum"), "10 1 2 3 0 0 0 1\n10.01 1 2 3.01 0 0 0 1\n");
}

TEST(CliImportMocap, BadCsvExitsTwoAndWritesNothing) {
  const fs::path dir = scratch_dir("mocap_bad");
  std::ofstream(dir / "in.csv") << "secs,x,y,z\n10,1,2,3\n";
  const CliRun r = run_cli(
      "import mocap '" + (dir / "in.csv").string() + "' -o '" + (dir / "out.tum").string() + "'",
      dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "uavtrack: " + (dir / "in.csv").string() +
                       ": line 1: missing column 'nsecs' (needs secs, nsecs, x, y, z in the "
                       "header)\n");
  EXPECT_FALSE(fs::exists(dir / "out.tum"));
}

// A recording whose ground truth crosses the field of view 10 m ahead (y from -20 to 20 m).
fs::path crossing_recording(const fs::path& dir) {
  const fs::path rec = dir / "crossing";
  const RecordingMeta meta;
  RecordingWriter writer(rec, meta);
  ScanBuffer scan;
  scan.start_ns = 0;
  scan.push_back({10, 0, 0, 7, 0, 0, 0});
  writer.write_scan(scan.view());
  Trajectory gt;
  for (int i = 0; i <= 1000; ++i) gt.push_back(0.01 * i, {10, -20 + 0.04 * i, 0});
  writer.set_ground_truth(gt);
  writer.finish();
  return rec;
}

void write_estimate(const fs::path& path, double off_from_s, double off_to_s) {
  std::ofstream out(path);
  for (int i = 0; i <= 1000; i += 10) {
    const double t = 0.01 * i;
    const double dz = t >= off_from_s && t < off_to_s ? 2.0 : 0.0;
    out << t << " 10 " << -20 + 0.04 * i << " " << dz << " 0 0 0 1\n";
  }
}

TEST(CliEval, ScoresAnOutsideEstimate) {
  const fs::path dir = scratch_dir("eval");
  const fs::path rec = crossing_recording(dir);
  write_estimate(dir / "perfect.tum", -1, -1);
  write_estimate(dir / "perturbed.tum", 4, 5);  // 2 m off for 1 s in view
  const CliRun perfect =
      run_cli("eval --json '" + rec.string() + "' '" + (dir / "perfect.tum").string() + "'", dir);
  ASSERT_EQ(perfect.code, 0) << perfect.err;
  const auto p = nlohmann::json::parse(perfect.out);
  EXPECT_LT(p["ape"]["mean"].get<double>(), 1e-9);
  EXPECT_EQ(p["quality"]["observable"]["coverage"].get<double>(), 1.0);
  EXPECT_TRUE(p["ape_aligned"].is_null());  // a straight line: no SE(3) alignment exists
  const CliRun perturbed =
      run_cli("eval --json '" + rec.string() + "' '" + (dir / "perturbed.tum").string() + "'", dir);
  ASSERT_EQ(perturbed.code, 0) << perturbed.err;
  const auto q = nlohmann::json::parse(perturbed.out);
  EXPECT_NEAR(q["ape"]["mean"].get<double>(), 2.0 * 10 / 101, 1e-6);
  EXPECT_NEAR(q["quality"]["observable"]["coverage"].get<double>(), 1 - 1.0 / 4.32, 0.01);
  EXPECT_EQ(q["quality"]["observable"]["reacquisitions"].get<int>(), 1);
  EXPECT_EQ(q["quality"]["loss_events"].get<int>(), 1);
}

TEST(CliEval, BadEstimateExitsTwoWithOneLine) {
  const fs::path dir = scratch_dir("eval-bad");
  const fs::path rec = crossing_recording(dir);
  std::ofstream(dir / "bad.tum") << "0 1 2\n";
  const CliRun r = run_cli("eval '" + rec.string() + "' '" + (dir / "bad.tum").string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("uavtrack: "));
  EXPECT_THAT(r.err, HasSubstr("bad.tum"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

// Issue 25 #10: huge finite values gave APE inf (null in --json) with exit 0; now each is exit 2
// and one line naming the file and where, before anything is printed or written.
TEST(CliHugeValues, ApeEvalInfoAndRunExitTwoNamingWhere) {
  const fs::path dir = scratch_dir("huge");
  const fs::path rec = crossing_recording(dir);
  write_estimate(dir / "est.tum", -1, -1);
  std::ofstream(dir / "huge.tum") << "0 1e308 0 0 0 0 0 1\n0.1 -1e308 0 0 0 0 0 1\n";
  const std::string huge_line =
      "uavtrack: " + (dir / "huge.tum").string() + ": line 1: field 'tx': beyond +-1e+07 m: 1e+308\n";
  for (const std::string& args :
       {"ape --json '" + (dir / "huge.tum").string() + "' '" + (dir / "est.tum").string() + "'",
        "eval --json '" + rec.string() + "' '" + (dir / "huge.tum").string() + "'"}) {
    const CliRun r = run_cli(args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(r.err, huge_line) << args;
  }
  // A recording whose metadata holds 1e308: info and run stop at the key, run writes nothing.
  const std::string good = slurp(rec / "recording.json");
  auto meta = nlohmann::json::parse(good);
  meta["scan_period_s"] = 1e308;
  std::ofstream(rec / "recording.json", std::ios::trunc) << meta.dump();
  const std::string period_line = "uavtrack: " + (rec / "recording.json").string() +
                                  ": scan_period_s: must be within [0.0001, 1], found 1e+308\n";
  const CliRun info = run_cli("info --json '" + rec.string() + "'", dir);
  EXPECT_EQ(info.code, 2);
  EXPECT_EQ(info.err, period_line);
  meta = nlohmann::json::parse(good);
  meta["sensor_to_world"][0][0] = 1e300;  // the NaN estimate that made run spin (#5)
  std::ofstream(rec / "recording.json", std::ios::trunc) << meta.dump();
  const CliRun run = run_cli("run '" + rec.string() + "' -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.err, "uavtrack: " + (rec / "recording.json").string() +
                         ": sensor_to_world: beyond +-1e+15, found 1e+300\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// The library names a spec's field; the command names the flag that set it, or else the key of
// the config file it came from.
TEST(CliSweep, SpecErrorsNameTheFlagOrTheConfigKey) {
  const fs::path dir = scratch_dir("sweep_errors");
  const std::string sweep =
      "sweep '" + small_recording(dir).string() + "' -o '" + (dir / "out").string() + "'";
  const CliRun flag = run_cli(sweep + " --scans 2,2", dir);
  EXPECT_EQ(flag.code, 2);
  EXPECT_EQ(flag.err, "uavtrack: --scans: duplicate value\n");
  const fs::path config = dir / "sweep.json";
  std::ofstream(config) << R"({"radii": [0]})";
  const CliRun key = run_cli(sweep + " --config '" + config.string() + "'", dir);
  EXPECT_EQ(key.code, 2);
  EXPECT_EQ(key.err, "uavtrack: " + config.string() + ": radii: a radius must be > 0\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliRun, WritesItsThreeFilesAsOneFolderAndReplacesOnlyItsOwn) {
  const fs::path dir = scratch_dir("run_outputs");
  testing_support::write_synthetic_recording(dir / "rec", 1.0);
  const std::string args =
      "run '" + (dir / "rec").string() + "' -o '" + (dir / "out").string() + "'";
  ASSERT_EQ(run_cli(args, dir).code, 0);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir / "out"))
    names.insert(entry.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"estimate.tum", "frames.csv", "summary.json"}));
  const std::string summary = slurp(dir / "out" / "summary.json");
  ASSERT_EQ(run_cli(args + " --filter cv", dir).code, 0);  // replaced whole
  EXPECT_NE(slurp(dir / "out" / "summary.json"), summary);

  std::ofstream(dir / "out" / "notes.txt") << "mine";
  const CliRun r = run_cli(args, dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("holds notes.txt, which a run does not write"));
  EXPECT_EQ(slurp(dir / "out" / "notes.txt"), "mine");
  std::size_t partials = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    partials += entry.path().filename().string().find(".partial-") != std::string::npos;
  EXPECT_EQ(partials, 0u);
}

TEST(CliParse, AnUnknownOptionIsOneLineAndExitTwo) {
  const fs::path dir = scratch_dir("parse_unknown");
  const CliRun r = run_cli("sweep --bogus -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, StartsWith("uavtrack: sweep: "));
  EXPECT_THAT(r.err, HasSubstr("--bogus"));
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliParse, AMissingRequiredOptionAndAnUnknownCommandAreOneLineEach) {
  const fs::path dir = scratch_dir("parse_missing");
  for (const char* args : {"sweep rec", "no-such-command", "run", "sweep --threads=-1 -o x"}) {
    const CliRun r = run_cli(args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_THAT(r.err, StartsWith("uavtrack: ")) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
  }
}

TEST(CliParse, HelpStillPrintsInFull) {
  const fs::path dir = scratch_dir("parse_help");
  const CliRun r = run_cli("sweep --help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("--reuse-results-from-other-code"));
  EXPECT_GT(lines(r.out), 10u);
}

// Every JSON input rejects a key it does not know, naming its path: a one-bit typo must not
// silently leave a default in place.
struct UnknownKeys : ::testing::Test {
  fs::path dir = scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path datasets = fs::path(UAVTRACK_SOURCE_DIR) / "datasets";

  void expect_rejected(const std::string& args, const fs::path& file, const std::string& key) {
    const CliRun r = run_cli(args, dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err, "uavtrack: " + file.string() + ": " + key + ": unknown key\n");
  }
  // A copy of a shipped file with one more key.
  fs::path with_key(const fs::path& shipped, const std::string& key) const {
    auto j = nlohmann::json::parse(slurp(shipped));
    j[key] = 1;
    const fs::path copy = dir / shipped.filename();
    std::ofstream(copy) << j.dump(1);
    return copy;
  }
  fs::path preset(const std::string& scene, const std::string& uav,
                  const std::string& extra = "") const {
    const fs::path p = dir / "preset.json";
    std::ofstream(p) << R"({"name": "p", "description": "d", "scene": ")" << scene
                     << R"(", "uav": ")" << uav << R"(", "trajectory": {"waypoints": ")"
                     << (datasets / "trajectories" / "hover.json").string()
                     << R"("}, "sensor": {"position_m": [0, 0, 1.2]}, "duration_s": 0.05)" << extra
                     << "}";
    return p;
  }
  std::string simulate(const fs::path& preset_file) const {
    return "simulate --preset '" + preset_file.string() + "' -q -o '" + (dir / "out").string() +
           "'";
  }
};

TEST_F(UnknownKeys, RecordingJsonWithAFlippedBit) {
  const fs::path rec = dir / "rec";
  RecordingMeta meta;
  meta.sensor.parameters = {{"angular_noise_deg", 0.05}, {"range_noise_m", 0.02}};
  RecordingWriter writer(rec, meta);
  writer.finish();
  std::string text = slurp(rec / "recording.json");
  ASSERT_EQ(run_cli("info '" + rec.string() + "'", dir).code, 0);
  text.replace(text.find("angular_noise_deg"), 17, "angul!r_noise_deg");
  std::ofstream(rec / "recording.json", std::ios::trunc) << text;
  expect_rejected("info '" + rec.string() + "'", rec / "recording.json",
                  "sensor.parameters.angul!r_noise_deg");
}

TEST_F(UnknownKeys, Preset) {
  const std::string scene = (datasets / "scenes" / "open-field.json").string();
  const std::string uav = (datasets / "uavs" / "dji-tello.json").string();
  ASSERT_EQ(run_cli(simulate(preset(scene, uav)), dir).code, 0);
  expect_rejected(simulate(preset(scene, uav, R"(, "sede": 2)")), dir / "preset.json", "sede");
}

TEST_F(UnknownKeys, Scene) {
  const fs::path scene = with_key(datasets / "scenes" / "open-field.json", "grund");
  const std::string uav = (datasets / "uavs" / "dji-tello.json").string();
  expect_rejected(simulate(preset(scene.string(), uav)), scene, "grund");
}

TEST_F(UnknownKeys, UavModel) {
  const std::string scene = (datasets / "scenes" / "open-field.json").string();
  const fs::path uav = with_key(datasets / "uavs" / "dji-tello.json", "size");
  expect_rejected(simulate(preset(scene, uav.string())), uav, "size");
}

TEST_F(UnknownKeys, TrackerConfig) {
  const fs::path config = dir / "config.json";
  std::ofstream(config) << R"({"filter": "kf", "kf": {"sigma_q": 1}})";
  expect_rejected("run '" + small_recording(dir).string() + "' --config '" + config.string() +
                      "' -o '" + (dir / "run").string() + "'",
                  config, "kf.sigma_q");
  EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST_F(UnknownKeys, SweepSpec) {
  const fs::path config = dir / "sweep.json";
  std::ofstream(config) << R"({"scans": [2], "tracker": {"radius": 0.6}})";
  expect_rejected("sweep '" + small_recording(dir).string() + "' --config '" + config.string() +
                      "' -q -o '" + (dir / "sweep").string() + "'",
                  config, "tracker.radius");
  EXPECT_FALSE(fs::exists(dir / "sweep"));
}


// Points in front of the sensor (x 5..54 m) for 0.1 s from t = 1 s, and a ground truth of
// `poses` from `t0` at `start`.
fs::path recording_with_truth(const fs::path& rec, double t0, const Eigen::Vector3d& start) {
  RecordingMeta meta;
  meta.initial_time_s = t0;
  meta.initial_position_world = start;
  RecordingWriter writer(rec, meta);
  for (int k = 0; k < 10; ++k) {
    ScanBuffer scan;
    scan.start_ns = 1'000'000'000 + k * 10'000'000;
    for (int i = 0; i < 50; ++i)
      scan.push_back({5.0f + i, -2.0f + 0.1f * i, 0.5f, 7, 0, static_cast<std::uint8_t>(i % 6),
                      1000u * i});
    writer.write_scan(scan.view());
  }
  Trajectory gt;
  for (int i = 0; i <= 10; ++i) gt.push_back(t0 + 0.01 * i, start);
  writer.set_ground_truth(gt);
  writer.finish();
  return rec;
}

TEST(CliPreflight, ClocksApartRunRefusesImportWarns) {
  const fs::path dir = scratch_dir("preflight_clocks");
  const fs::path rec = recording_with_truth(dir / "rec", 1690467001.0, {10, 0, 0.5});
  const CliRun run = run_cli("run '" + rec.string() + "' -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(run.code, 2);
  EXPECT_THAT(run.err, StartsWith("uavtrack: " + rec.string() + ": ground truth: "));
  EXPECT_THAT(run.err, HasSubstr("the clocks differ by about 1690467000.000 s: run `uavtrack calibrate`"));
  EXPECT_EQ(lines(run.err), 1u);
  EXPECT_FALSE(fs::exists(dir / "out"));

  const fs::path bag = dir / "rec.mcap", imported = dir / "imported";
  ASSERT_EQ(run_cli("export bag '" + rec.string() + "' -o '" + bag.string() + "'", dir).code, 0);
  const CliRun import =
      run_cli("import bag '" + bag.string() + "' -o '" + imported.string() + "'", dir);
  EXPECT_EQ(import.code, 0);
  EXPECT_THAT(import.err, StartsWith("uavtrack: warning: " + imported.string() + ": ground truth:"));
  EXPECT_THAT(import.err, HasSubstr("the clocks differ by about 1690467000.000 s"));
  EXPECT_TRUE(fs::exists(imported / "recording.json"));
}

TEST(CliPreflight, StartOutsideTheViewAndThePointsRunRefuses) {
  const fs::path dir = scratch_dir("preflight_start");
  const fs::path rec = recording_with_truth(dir / "rec", 1.0, {3.3, 13.2, 0.2});
  const CliRun run = run_cli("run '" + rec.string() + "' -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(run.code, 2);
  EXPECT_THAT(run.err, StartsWith("uavtrack: " + rec.string() + ": initial_position_world: "));
  EXPECT_THAT(run.err, HasSubstr("(3.3, 13.2, 0.2) in the sensor frame"));
  EXPECT_THAT(run.err, HasSubstr("is sensor_to_world missing?"));
  EXPECT_EQ(lines(run.err), 1u);
  // In view: tracked (then judged) as before.
  const fs::path seen = recording_with_truth(dir / "seen", 1.0, {10, 0, 0.5});
  EXPECT_EQ(run_cli("run '" + seen.string() + "' -o '" + (dir / "out").string() + "'", dir).code, 0);
}

double coverage_of(const fs::path& run_dir) {
  return nlohmann::json::parse(slurp(run_dir / "summary.json")).at("quality").at("coverage").get<double>();
}

// export bag of a flight with its calibration hidden, import bag --calibrate, run: as tracking
// the original.
TEST(CliCalibrate, HallFlightThroughItsBag) {
  const fs::path dir = scratch_dir("calibrate_hall");
  const fs::path original = testing_support::simulate_flight(dir, testing_support::kHallFlight, 10.0);
  const fs::path hidden =
      testing_support::hide_calibration(Recording::open(original), dir / "hidden");
  const fs::path bag = dir / "flight.mcap", calibrated = dir / "calibrated";
  ASSERT_EQ(run_cli("export bag '" + hidden.string() + "' -o '" + bag.string() + "'", dir).code, 0);
  const CliRun import =
      run_cli("import bag '" + bag.string() + "' --calibrate -o '" + calibrated.string() + "'", dir);
  ASSERT_EQ(import.code, 0) << import.err;
  EXPECT_THAT(import.out, HasSubstr("clock offset 1690467000.12"));
  const auto meta = nlohmann::json::parse(slurp(calibrated / "recording.json"));
  EXPECT_NEAR(meta.at("calibration").at("clock_offset_s").get<double>(),
              testing_support::kHiddenClockOffset, 0.005);
  // Warned exactly when the offset's 95 % interval is wider than +-5 ms (10 s of flight leave
  // it so here), the warning naming the recording the user has, not its staged copy.
  const double offset_se =
      meta.at("calibration").at("standard_error").at("clock_offset_s").get<double>();
  EXPECT_GT(offset_se, 0.0);
  if (2 * offset_se > 0.005) {
    EXPECT_THAT(import.err, StartsWith("uavtrack: warning: " + calibrated.string() +
                                       ": calibration: the clock offset is determined to +-"));
    EXPECT_EQ(std::count(import.err.begin(), import.err.end(), '\n'), 1) << import.err;
  } else {
    EXPECT_EQ(import.err, "");
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos);

  const std::string robust = " --tracker robust -o '";
  ASSERT_EQ(run_cli("run '" + calibrated.string() + "'" + robust + (dir / "a").string() + "'", dir).code, 0);
  ASSERT_EQ(run_cli("run '" + original.string() + "'" + robust + (dir / "b").string() + "'", dir).code, 0);
  EXPECT_NEAR(coverage_of(dir / "a"), coverage_of(dir / "b"), 0.02);

  const CliRun json = run_cli("calibrate '" + calibrated.string() + "' --json -o '" +
                                  (dir / "again").string() + "'", dir);
  ASSERT_EQ(json.code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_NEAR(j.at("clock_offset_s").get<double>(), 0.0, 0.005);  // already on the LiDAR's clock
  EXPECT_GT(j.at("inlier_share").get<double>(), 0.8);
  EXPECT_EQ(j.contains("caveat"),
            2 * j.at("standard_error").at("clock_offset_s").get<double>() > 0.005);
}

TEST(CliCalibrate, AStraightLineIsRefusedWithTheReason) {
  const fs::path dir = scratch_dir("calibrate_line");
  testing_support::FlightSetup line = testing_support::kOpenFieldFlight;
  line.amplitude = {0.0, 3.0, 0.0};  // across the view and back
  const fs::path hidden = testing_support::hide_calibration(
      Recording::open(testing_support::simulate_flight(dir, line, 8.0)), dir / "hidden");
  const CliRun r =
      run_cli("calibrate '" + hidden.string() + "' -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("uavtrack: " + hidden.string() + ": calibration: "));
  // Which reason depends on how much of the line the tracker kept (too few frames, or a line:
  // the hand-made cases of Calibration.RefusesHoverLineAndTooFew check each); never a guess.
  EXPECT_EQ(lines(r.err), 1u);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace uavtrack
