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

#include "engine/synthetic_recording.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

struct CliRun {
  int code;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "uavtrack_cli_io" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CliRun run_cli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = std::string("'") + UAVTRACK_CLI_PATH + "' " + args + " >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

fs::path small_recording(const fs::path& dir) {
  const fs::path rec = dir / "rec";
  const RecordingMeta meta;
  RecordingWriter writer(rec, meta);
  for (int k = 0; k < 10; ++k) {
    ScanBuffer scan;
    scan.start_ns = 1'000'000'000 + k * 10'000'000;
    for (int i = 0; i < 50; ++i)
      scan.push_back(
          {1.0f + i, -2.0f, 0.5f * k, 7, 0, static_cast<std::uint8_t>(i % 6), 1000u * i});
    scan.push_back({0, 0, 0, 0, 0, 0, 0});  // a no-return point: excluded from the extents
    writer.write_scan(scan.view());
  }
  Trajectory gt;
  for (int i = 0; i <= 5; ++i) gt.push_back(1.0 + 0.01 * i, {0, 0, 1});
  writer.set_ground_truth(gt);
  writer.finish();
  return rec;
}

TEST(CliInfo, SummarisesARecordingAsJson) {
  const fs::path dir = scratch("info_json");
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
  const fs::path dir = scratch("info_text");
  const CliRun r = run_cli("info '" + small_recording(dir).string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("scans         10\n"));
  EXPECT_THAT(r.out, HasSubstr("70.0% of the recording"));
  EXPECT_THAT(r.out, HasSubstr("x [1.000, 50.000]"));
}

TEST(CliInfo, CorruptRecordingExitsTwoWithOneLine) {
  const fs::path dir = scratch("info_corrupt");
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
  const fs::path dir = scratch("mocap");
  std::ofstream(dir / "in.csv") << "secs,nsecs,x,y,z\n10,0,1,2,3\n10,10000000,1,2,3.01\n";
  const CliRun r = run_cli(
      "import mocap '" + (dir / "in.csv").string() + "' -o '" + (dir / "out.tum").string() + "'",
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 rows, 2 poses kept"));
  EXPECT_EQ(slurp(dir / "out.tum"), "10 1 2 3 0 0 0 1\n10.01 1 2 3.01 0 0 0 1\n");
}

TEST(CliImportMocap, BadCsvExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("mocap_bad");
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

TEST(CliRun, WritesItsThreeFilesAsOneFolderAndReplacesOnlyItsOwn) {
  const fs::path dir = scratch("run_outputs");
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

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CliParse, AnUnknownOptionIsOneLineAndExitTwo) {
  const fs::path dir = scratch("parse_unknown");
  const CliRun r = run_cli("sweep --bogus -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, StartsWith("uavtrack: sweep: "));
  EXPECT_THAT(r.err, HasSubstr("--bogus"));
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliParse, AMissingRequiredOptionAndAnUnknownCommandAreOneLineEach) {
  const fs::path dir = scratch("parse_missing");
  for (const char* args : {"sweep rec", "no-such-command", "run", "sweep --threads=-1 -o x"}) {
    const CliRun r = run_cli(args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_THAT(r.err, StartsWith("uavtrack: ")) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
  }
}

TEST(CliParse, HelpStillPrintsInFull) {
  const fs::path dir = scratch("parse_help");
  const CliRun r = run_cli("sweep --help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("--reuse-results-from-other-code"));
  EXPECT_GT(lines(r.out), 10u);
}

}  // namespace
}  // namespace uavtrack
