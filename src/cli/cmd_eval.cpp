// `uavtrack eval REC EST.tum`: scores an estimate made by any tracker against the recording's
// ground truth, with the figures `run` gives its own runs: APE (unaligned and SE(3)-aligned),
// coverage, loss events, coverage while observable, re-acquisitions.
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "command.hpp"
#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack::cli {
namespace {

struct EvalOptions {
  std::string recording, estimate;
  ApeOptions ape;
  QualityOptions quality;
  bool json = false;
};

void print(const TrajectoryEvaluation& e) {
  const ObservableCoverage& o = e.quality.observable;
  std::cout << "poses matched         " << e.ape.matched << "\n"
            << "APE mean / rmse (m)   " << e.ape.mean << " / " << e.ape.rmse << "\n";
  if (e.ape_aligned) {
    std::cout << "  SE(3)-aligned       " << e.ape_aligned->mean << " / " << e.ape_aligned->rmse
              << "\n";
  } else {
    std::cout << "  SE(3)-aligned       n/a (" << e.alignment_failure << ")\n";
  }
  std::cout << "coverage              " << e.quality.coverage << "\n"
            << "coverage in view      " << o.coverage << " (" << o.observable_s
            << " s observable: " << json_io::name_of(o.observability) << ")\n"
            << "loss events           " << e.quality.loss_events << "\n"
            << "re-acquisitions       " << o.reacquisitions << " (longest " << o.max_reacquire_s
            << " s)\n"
            << "no output (s)         " << o.lost_output_s << "\n"
            << "false track (s)       " << o.false_track_s << "\n";
}

int run_eval(const EvalOptions& o) {
  if (!(o.quality.distance_m > 0) || !std::isfinite(o.quality.distance_m))
    throw UsageError("--d must be a positive number of metres");
  const Recording rec = Recording::open(o.recording, Verify::lazy);
  if (rec.ground_truth().empty())
    throw InputError(o.recording, "ground truth", "the recording has none to evaluate against");
  const Trajectory est = read_tum(o.estimate);
  TrajectoryEvaluation e;
  try {
    const auto sightings = TargetSightings::of(rec);
    e = evaluate_trajectory(est, rec.meta(), rec.ground_truth(), o.ape, o.quality,
                            sightings ? &*sightings : nullptr);
  } catch (const std::invalid_argument& error) {
    throw InputError(o.estimate, "against " + o.recording, error.what());
  }
  if (o.json) {
    std::cout << to_json(e).dump() << "\n";
  } else {
    print(e);
  }
  return 0;
}

CommandRegistration register_eval{
    "eval", [](CLI::App& app) {
      auto* sub = app.add_subcommand(
          "eval", "Score an estimate (TUM, world frame) from any tracker against a recording");
      auto o = std::make_shared<EvalOptions>();
      sub->add_option("REC", o->recording, "Recording directory (its ground truth)")->required();
      sub->add_option("EST", o->estimate, "Estimated trajectory (TUM, world frame)")->required();
      sub->add_option("--d", o->quality.distance_m, "Coverage distance D in metres")
          ->capture_default_str();
      sub->add_option("--max-age", o->quality.max_age_s,
                      "Coverage in view: an estimate older than this counts as none (s)")
          ->capture_default_str();
      sub->add_option("--t-max-diff", o->ape.t_max_diff, "APE association tolerance in seconds")
          ->capture_default_str();
      sub->add_flag("--json", o->json, "One JSON object");
      on_run(sub, [o] { return run_eval(*o); });
    }};

}  // namespace
}  // namespace uavtrack::cli
