// One run against another: median ratios with compare.py's U test, instruction ratios, flags.
//
// Time is normalised by the reference kernel measured in the same run: a benchmark's samples are
// divided by that run's reference median before the medians are compared and the U test runs,
// so a machine (or a noisy neighbour) that makes everything 20 % slower moves the reference too
// and flags nothing. Instruction counts need no normalisation: callgrind counts are exact.
#include "uavtrack/perf/compare.hpp"

#include <algorithm>
#include <limits>

namespace uavtrack::perf {
namespace {

std::vector<double> scaled(const std::vector<double>& samples, double factor) {
  std::vector<double> out(samples.size());
  std::transform(samples.begin(), samples.end(), out.begin(),
                 [factor](double s) { return s * factor; });
  return out;
}

// What a benchmark ran on; "" when its record does not say.
std::string data_of(const Record& run, const std::string& name) {
  const auto it = run.data.find(name);
  return it == run.data.end() ? std::string() : it->second;
}

double ratio(double now, double before) {
  if (before == 0) return now == 0 ? 1.0 : std::numeric_limits<double>::infinity();
  return now / before;
}

TimeDelta time_delta(const TimeStat& old_stat, const TimeStat& new_stat, double old_scale,
                     double new_scale, bool is_reference, const Thresholds& thresholds) {
  TimeDelta d;
  d.old_median_ns = old_stat.median_ns;
  d.new_median_ns = new_stat.median_ns;
  d.ratio = ratio(new_stat.median_ns, old_stat.median_ns);
  d.old_repetitions = old_stat.samples_ns.size();
  d.new_repetitions = new_stat.samples_ns.size();
  // The reference itself is the yardstick: it is compared raw and never flagged.
  if (is_reference) old_scale = new_scale = 1;
  d.normalised_ratio = ratio(new_stat.median_ns * new_scale, old_stat.median_ns * old_scale);
  if (std::min(d.old_repetitions, d.new_repetitions) >= kUTestMinRepetitions) {
    const auto test = mann_whitney_u(scaled(old_stat.samples_ns, old_scale),
                                     scaled(new_stat.samples_ns, new_scale));
    if (test) d.p_value = test->p_value;
  }
  const bool significant = d.p_value && *d.p_value < thresholds.alpha;
  d.regression = !is_reference && significant && d.normalised_ratio > 1 + thresholds.time;
  d.improvement = !is_reference && significant && d.normalised_ratio < 1 - thresholds.time;
  return d;
}

}  // namespace

bool Comparison::regression() const {
  return std::any_of(deltas.begin(), deltas.end(), [](const Delta& d) { return d.regression(); });
}

Comparison compare(const Record& old_run, const Record& new_run, const Thresholds& thresholds) {
  Comparison c;
  const auto old_ref = old_run.times.find(old_run.reference);
  const auto new_ref = new_run.times.find(new_run.reference);
  c.normalised = !old_run.reference.empty() && old_run.reference == new_run.reference &&
                 old_ref != old_run.times.end() && new_ref != new_run.times.end() &&
                 old_ref->second.median_ns > 0 && new_ref->second.median_ns > 0;
  const double old_scale = c.normalised ? 1 / old_ref->second.median_ns : 1;
  const double new_scale = c.normalised ? 1 / new_ref->second.median_ns : 1;
  if (c.normalised) c.reference_ratio = new_ref->second.median_ns / old_ref->second.median_ns;

  std::map<std::string, Delta> deltas;
  c.same_clock = old_run.clock == new_run.clock;
  for (const auto& [name, new_stat] : c.same_clock ? new_run.times : decltype(new_run.times){}) {
    const auto old_stat = old_run.times.find(name);
    if (old_stat == old_run.times.end()) continue;
    if (data_of(old_run, name) != data_of(new_run, name)) {
      c.other_data.push_back(name);
      continue;
    }
    deltas[name].time = time_delta(old_stat->second, new_stat, old_scale, new_scale,
                                   c.normalised && name == new_run.reference, thresholds);
  }
  for (const auto& [name, new_count] : new_run.instructions) {
    const auto old_count = old_run.instructions.find(name);
    if (old_count == old_run.instructions.end()) continue;
    InstructionDelta d;
    d.old_count = old_count->second;
    d.new_count = new_count;
    d.ratio = ratio(static_cast<double>(new_count), static_cast<double>(d.old_count));
    d.regression = d.ratio > 1 + thresholds.instructions;
    d.improvement = d.ratio < 1 - thresholds.instructions;
    deltas[name].instructions = d;
  }
  for (auto& [name, delta] : deltas) {
    delta.name = name;
    c.deltas.push_back(std::move(delta));
  }
  const auto note_missing = [](const auto& from, const auto& in, std::vector<std::string>& out) {
    for (const auto& entry : from)
      if (!in.count(entry.first)) out.push_back(entry.first);
  };
  note_missing(new_run.times, old_run.times, c.added);
  note_missing(new_run.instructions, old_run.instructions, c.added);
  note_missing(old_run.times, new_run.times, c.removed);
  note_missing(old_run.instructions, new_run.instructions, c.removed);
  return c;
}

}  // namespace uavtrack::perf
