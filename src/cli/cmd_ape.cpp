// `uavtrack ape REF.tum EST.tum`: evo_ape's APE (translation part) and its printout.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/eval/ape.hpp"
#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack::cli {
namespace {

struct ApeCommandOptions {
  std::string reference, estimate;
  ApeOptions ape;
  bool json = false;
};

// evo's title line for the alignment chosen (evo/main_ape.py).
std::string alignment_title(const ApeOptions& o) {
  if (o.align)
    return o.correct_scale ? "(with Sim(3) Umeyama alignment)" : "(with SE(3) Umeyama alignment)";
  return o.correct_scale ? "(scale corrected)" : "(not aligned)";
}

// evo's Result.pretty_str: "{:>10}\t{:.6f}" per statistic, sorted by name.
void print_like_evo(const ApeStats& s, const ApeOptions& o) {
  std::cout << "APE w.r.t. translation part (m)\n" << alignment_title(o) << "\n\n";
  const std::pair<const char*, double> stats[] = {
      {"max", s.max},   {"mean", s.mean}, {"median", s.median}, {"min", s.min},
      {"rmse", s.rmse}, {"sse", s.sse},   {"std", s.std}};
  for (const auto& [name, value] : stats) {
    char line[64];
    std::snprintf(line, sizeof line, "%10s\t%.6f\n", name, value);
    std::cout << line;
  }
}

int run_ape(const ApeCommandOptions& o) {
  if (!(o.ape.t_max_diff >= 0) || !std::isfinite(o.ape.t_max_diff))
    throw UsageError("--t-max-diff must be a non-negative number of seconds");
  const Trajectory ref = read_tum(o.reference);
  const Trajectory est = read_tum(o.estimate);
  ApeStats s;
  try {
    s = ape(ref, est, o.ape);
  } catch (const std::invalid_argument& e) {  // nothing associated, or degenerate alignment
    throw InputError(o.estimate, "against " + o.reference, e.what());
  }
  const nlohmann::json result = to_json(s);
  require_finite(result, o.estimate);
  if (o.json) {
    std::cout << result.dump() << "\n";
  } else {
    print_like_evo(s, o.ape);
  }
  return 0;
}

CommandRegistration register_ape{
    "ape", [](CLI::App& app) {
      auto* sub =
          app.add_subcommand("ape", "Absolute position error of a TUM trajectory, as evo_ape");
      auto o = std::make_shared<ApeCommandOptions>();
      sub->add_option("REF", o->reference, "Reference trajectory (TUM)")->required();
      sub->add_option("EST", o->estimate, "Estimated trajectory (TUM)")->required();
      sub->add_flag("-a,--align", o->ape.align, "SE(3) Umeyama alignment (Sim(3) with -s)");
      sub->add_flag("-s,--correct-scale", o->ape.correct_scale,
                    "Correct the scale (alone: scale only)");
      sub->add_option("--t-max-diff", o->ape.t_max_diff, "Association tolerance in seconds")
          ->capture_default_str();
      sub->add_flag("--json", o->json,
                    "One JSON object: rmse, mean, median, std, min, max, sse, matched");
      on_run(sub, [o] { return run_ape(*o); });
    }};

}  // namespace
}  // namespace uavtrack::cli
