// The perf layer's file inputs: the same bytes are read as a history (reports/perf/history.jsonl),
// a Google Benchmark JSON report and a callgrind output; two records read from the history are
// then compared, as `uavtrack perf` does with the newest and its predecessor.
#include "fuzz_support.hpp"
#include "uavtrack/perf/compare.hpp"
#include "uavtrack/perf/history.hpp"

UAVTRACK_FUZZ_TARGET(perf_history) {
  using namespace uavtrack;
  const auto input = fuzz::scratch_dir() / "perf_input";
  fuzz::write_file(input, fuzz::as_text(data, size));
  fuzz::guarded([&] {
    const std::vector<perf::Record> history = perf::read_history(input);
    if (history.size() >= 2) (void)perf::compare(history[history.size() - 2], history.back());
    if (!history.empty()) (void)perf::find_record(history, history.back().commit.substr(0, 7));
  });
  fuzz::guarded([&] {
    perf::Record record;
    record.clock = size % 2 == 1 ? "real" : "cpu";
    perf::read_benchmark_json(input, record);
  });
  return fuzz::guarded([&] { (void)perf::read_callgrind_total(input); });
}
