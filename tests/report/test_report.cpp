// `report`: every file of the report is produced from a small sweep.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "engine/synthetic_recording.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/runner.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/report/report.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack::report {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Report, WritesEveryFileOfTheReport) {
  const fs::path root =
      fs::path(::testing::TempDir()) / ("uavtrack_report_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  testing_support::write_synthetic_recording(root / "flight", 1.0, 3);
  engine::SweepSpec spec;
  spec.recordings = {root / "flight"};
  spec.scans_per_frame = {2, 5};
  spec.sliding = {false, true};
  spec.backends = {std::string(kReferenceBackend)};
  for (const SearchBackendEntry* b : search_backends())
    if (!b->exact) {
      spec.backends.emplace_back(b->name);  // one approximate backend for the accuracy comparison
      break;
    }
  engine::SweepOptions options;
  options.out_dir = root / "sweep";
  options.progress = engine::ProgressMode::quiet;
  options.timing_max_frames = 20;
  const auto outcome = engine::run_sweep(spec, options);

  fs::create_directories(root / "report");
  std::ofstream(root / "report" / "keep.txt") << "unrelated";
  const ReportOutcome report = write_report({root / "sweep", root / "report", true});
  EXPECT_EQ(report.runs, outcome.plan.combinations.size());
  EXPECT_EQ(report.missing, 0u);
  EXPECT_TRUE(fs::exists(root / "report" / "keep.txt"));  // the folder is not replaced whole

  const std::string md = slurp(root / "report" / "report.md");
  EXPECT_NE(md.find("0.0567"), std::string::npos);  // the paper's KF N=2 beside ours
  EXPECT_NE(md.find("1.5035"), std::string::npos);  // EKF N=2
  EXPECT_NE(md.find("single-threaded timing pass"), std::string::npos);
  const std::string html = slurp(root / "report" / "report.html");
  EXPECT_NE(html.find("data:image/png;base64,iVBORw0KGgo"), std::string::npos);
  EXPECT_EQ(html.find("src=\"figures/"), std::string::npos);  // self-contained

  std::size_t pngs = 0;
  for (const auto& e : fs::recursive_directory_iterator(root / "report" / "figures"))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, report.figures);
  // boxplot, error over time, latency, trajectories (3 filters x 2 N x 2 modes), and the
  // approximate-backend comparison when one exists.
  EXPECT_EQ(report.figures, 3u + 12u + (spec.backends.size() > 1 ? 1u : 0u));

  std::istringstream csv(slurp(root / "report" / "results.csv"));
  std::string line;
  std::size_t rows = 0;
  std::getline(csv, line);
  // The columns come from the result field lists; scripts index them by position, so their
  // order is pinned. Which observability counted comes last, so the others kept their places.
  EXPECT_EQ(line,
            "recording,filter,scans,mode,backend,radius_m,ape_mean_m,ape_median_m,ape_rmse_m,"
            "ape_std_m,ape_max_m,matched,coverage,coverage_in_view,reacquisitions,max_reacquire_s,"
            "false_track_s,loss_events,time_to_first_loss_s,detection_rate,"
            "points_per_detection,latency_p50_ms,latency_p95_ms,latency_p99_ms,frames,"
            "frames_computed_by_backend,frames_compared_with_brute,hash,observability");
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, outcome.plan.combinations.size());
  const auto json = engine::ResultStore::read_json(root / "report" / "results.json");
  EXPECT_EQ(json.at("runs").size(), outcome.plan.combinations.size());
  EXPECT_DOUBLE_EQ(json.at("paper_mean_ape_m").at("kf").at("2").get<double>(), 0.0567);
  // Coverage while observable goes from each run's summary into the tables and the files.
  EXPECT_NE(md.find("| in view |"), std::string::npos);
  for (const auto& run : json.at("runs")) {
    ASSERT_TRUE(run.at("coverage_in_view").is_number());
    EXPECT_TRUE(run.at("observability") == "fov" || run.at("observability") == "fov+hits");
    EXPECT_GE(run.at("coverage_in_view").get<double>(), 0.0);
    EXPECT_LE(run.at("coverage_in_view").get<double>(), 1.0);
  }

  EXPECT_THROW(write_report({root / "flight", root / "bad", true}), InputError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace uavtrack::report
