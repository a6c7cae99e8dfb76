#pragma once
// Two records compared benchmark by benchmark: instruction counts by ratio, times by a U test on
// samples normalised by each run's reference kernel (so a slower machine is not a regression).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/perf/history.hpp"

namespace uavtrack::perf {

struct Thresholds {
  double instructions = 0.02;  // flag instruction counts more than 2 % above the old ones
  double time = 0.10;          // flag a significant (U test) slowdown of more than 10 %
  double alpha = 0.05;         // U test significance level (compare.py's default)
};

struct TimeDelta {
  double old_median_ns = 0, new_median_ns = 0;
  double ratio = 1;               // new / old medians
  double normalised_ratio = 1;    // the same, each divided by its run's reference kernel median
  std::optional<double> p_value;  // on the normalised samples; none under 2 repetitions a side
  std::size_t old_repetitions = 0, new_repetitions = 0;
  bool regression = false;
  bool improvement = false;  // significant and more than `time` faster
};

struct InstructionDelta {
  std::uint64_t old_count = 0, new_count = 0;
  double ratio = 1;
  bool regression = false;
  bool improvement = false;
};

struct Delta {
  std::string name;
  std::optional<TimeDelta> time;
  std::optional<InstructionDelta> instructions;
  bool regression() const {
    return (time && time->regression) || (instructions && instructions->regression);
  }
};

struct Comparison {
  std::string label;          // "previous" or "baseline"
  std::size_t old_index = 0;  // positions in the history
  std::size_t new_index = 0;
  bool normalised = false;     // both runs measured the reference kernel
  bool same_clock = true;      // else times are not compared at all
  double reference_ratio = 1;  // new / old reference kernel medians (the machine's speed)
  std::vector<Delta> deltas;   // benchmarks present in both runs, by name
  std::vector<std::string> added, removed;  // present in only the new / the old run
  // Timed in both runs but on different data (Record::data): their times are not compared.
  std::vector<std::string> other_data;
  bool regression() const;
};

Comparison compare(const Record& old_run, const Record& new_run, const Thresholds& thresholds = {});

}  // namespace uavtrack::perf
