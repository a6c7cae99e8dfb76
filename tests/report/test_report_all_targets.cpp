// The report's "Several targets" section: an all-targets sweep's runs (sweep --all-targets) as a
// table of rounded multi-target figures, a figure, rows in results.json and
// results-all-targets.csv; nothing of it without such a sweep, and nothing of such a sweep in
// the single-target sections.
#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/two_movers_recording.hpp"
#include "report/hand_made_sweep.hpp"
#include "report/small_report.hpp"
#include "results_files.hpp"
#include "uavtrack/engine/runner.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/report/report.hpp"

namespace uavtrack::report {
namespace {
namespace fs = std::filesystem;
using engine::ResultStore;
using testing_support::has;
using testing_support::slurp;

// The table row the report should show for a run file: its figures rounded to 3 decimals.
std::string expected_row(const nlohmann::json& run) {
  const nlohmann::json& s = run.at("summary");
  const auto three = [](const nlohmann::json& v) { return fixed(v.get<double>(), 3); };
  return "| two_movers | robust kf | " + run.at("scans").dump() + " | tumbling | " +
         three(s.at("MOTA")) + " | " + three(run.at("metrics").at("CLEAR").at("MOTP")) + " | " +
         three(s.at("IDF1")) + " | " + three(s.at("HOTA")) + " | " + three(s.at("DetA")) +
         " | " + three(s.at("AssA")) + " | " + s.at("IDSW").dump() + " | " + s.at("Frag").dump() +
         " | " + run.at("tracks").dump() + " |";
}

TEST(ReportAllTargets, TheSectionShowsEachRunsRoundedFiguresOnlyWhenASweepCarriedThem) {
  const fs::path root = fs::path(::testing::TempDir()) /
                        ("uavtrack_report_all_targets_" + std::to_string(::getpid()));
  testing_support::write_small_sweep(root);  // a single-target sweep: root/sweep
  testing_support::two_movers_recording(root);
  engine::SweepSpec spec;
  spec.recordings = {root / "two_movers"};
  spec.scans_per_frame = {5};
  spec.all_targets = true;
  engine::default_all_targets_trackers(spec);
  engine::SweepOptions options;
  options.out_dir = root / "sweep-all-targets";
  options.progress = engine::ProgressMode::quiet;
  const engine::SweepOutcome swept = engine::run_sweep(spec, options);
  ASSERT_EQ(swept.plan.combinations.size(), 1u);
  const nlohmann::json run = ResultStore::read_json(
      ResultStore(options.out_dir).run_path(swept.plan.combinations[0].hash));

  // The all-targets sweep alone.
  const fs::path out = root / "report";
  const ReportOutcome alone = write_report({{options.out_dir}, out, true});
  EXPECT_EQ(alone.runs, 0u);
  EXPECT_EQ(alone.all_targets_runs, 1u);
  EXPECT_EQ(alone.figures, 1u);  // IDF1 against N
  const std::string md = slurp(out / "report.md");
  EXPECT_TRUE(has(md, "## Several targets\n")) << md;
  EXPECT_TRUE(has(md, "| recording | tracker | N | mode | MOTA | MOTP | IDF1 | HOTA | DetA | "
                           "AssA | ID switches | fragmentations | tracks born |"))
      << md;
  EXPECT_TRUE(has(md, expected_row(run))) << expected_row(run) << "\n" << md;
  // For people: rounded, not every digit (the run's HOTA, a mean over 19 thresholds, has more
  // than 3 decimals).
  const std::string hota = run.at("summary").at("HOTA").dump();
  ASSERT_GT(hota.size(), 5u) << run.at("summary").dump();
  EXPECT_FALSE(has(md, hota)) << hota;
  EXPECT_FALSE(has(md, "## Accuracy"));  // no single-target runs to show
  EXPECT_TRUE(has(slurp(out / "report.html"), "Several targets"));
  EXPECT_LE(testing_support::png_width(out / "figures" / "all_targets_idf1.png"), 2000);
  EXPECT_GT(testing_support::png_width(out / "figures" / "all_targets_idf1.png"), 0);
  const nlohmann::json results = ResultStore::read_json(out / "results.json");
  ASSERT_EQ(results.at("all_targets_runs").size(), 1u);
  EXPECT_EQ(results.at("all_targets_runs")[0].at("MOTA"), run.at("summary").at("MOTA"));
  EXPECT_EQ(results.at("all_targets_runs")[0].at("tracks"), run.at("tracks"));
  const std::string csv = slurp(out / "results-all-targets.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
  EXPECT_TRUE(has(csv, ",robust,kf,5,tumbling,2,")) << csv;

  // Beside a single-target sweep: its sections as before, the all-targets runs only here.
  const ReportOutcome both = write_report({{root / "sweep", options.out_dir}, out, true});
  EXPECT_EQ(both.runs, write_report({{root / "sweep"}, root / "single", true}).runs);
  const std::string both_md = slurp(out / "report.md");
  EXPECT_TRUE(has(both_md, "## Accuracy"));
  EXPECT_TRUE(has(both_md, expected_row(run)));
  EXPECT_FALSE(has(both_md, "two_movers (")) << "in the single-target recordings";

  // The single-target sweep alone into the same folder: the section and its files are gone.
  write_report({{root / "sweep"}, out, true});
  EXPECT_FALSE(has(slurp(out / "report.md"), "Several targets"));
  EXPECT_FALSE(fs::exists(out / "results-all-targets.csv"));
  EXPECT_FALSE(ResultStore::read_json(out / "results.json").contains("all_targets_runs"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace uavtrack::report
