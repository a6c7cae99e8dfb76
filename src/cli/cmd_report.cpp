// `uavtrack report DIR... -o reports/NAME`: tables, figures, report.md/html, results.json/csv.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavtrack/report/report.hpp"

namespace uavtrack::cli {
namespace {

struct ReportCliOptions {
  std::vector<std::string> sweeps;
  std::string output;
  bool no_trajectories = false;
};

CommandRegistration register_report{
    "report", [](CLI::App& app) {
      auto* sub =
          app.add_subcommand("report", "Render a sweep folder into a report (PNG, md, html)");
      auto o = std::make_shared<ReportCliOptions>();
      sub->add_option("DIR", o->sweeps,
                      "Sweep result folders, reported as one dataset (recordings and runs side "
                      "by side)")
          ->required();
      sub->add_option("-o,--output", o->output, "Report folder, e.g. reports/NAME")->required();
      sub->add_flag("--no-trajectories", o->no_trajectories, "Skip the per-combination images");
      on_run(sub, [o] {
        const report::ReportOutcome outcome = report::write_report(
            {{o->sweeps.begin(), o->sweeps.end()}, o->output, !o->no_trajectories});
        std::cout << o->output << "/report.html: " << outcome.runs << " combinations, ";
        if (outcome.all_targets_runs > 0)
          std::cout << outcome.all_targets_runs << " all-targets runs, ";
        std::cout << outcome.figures << " figures";
        if (outcome.missing) std::cout << " (" << outcome.missing << " planned runs missing)";
        std::cout << "\n";
        return 0;
      });
    }};

}  // namespace
}  // namespace uavtrack::cli
