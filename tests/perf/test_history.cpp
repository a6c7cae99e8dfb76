// The history file, Google Benchmark's JSON and callgrind's output as `uavtrack perf` reads them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "uavtrack/core/error.hpp"
#include "uavtrack/perf/history.hpp"

namespace uavtrack::perf {
namespace {

namespace fs = std::filesystem;

class PerfHistory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("perf-history-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  fs::path dir_;
};

Record sample_record(const std::string& commit) {
  Record r;
  r.commit = commit;
  r.dirty = true;
  r.subject = "Faster kd-tree \"builds\"";
  r.date = "2026-12-13T16:00:00Z";
  r.machine = {{"cpu", "Test CPU @ 2.0GHz"}, {"cpus", 2}};
  r.reference = kReferenceKernel;
  r.clock = "real";
  r.times[kReferenceKernel] = time_stat({501234.5, 499876.25, 500000});
  r.times["Search/brute/sliding/N:10/Q:1"] = time_stat({12.345678, 12.5, 12.25});
  r.data["Search/brute/sliding/N:10/Q:1"] = "open-field-paper-0123abcd";
  r.instructions["Replay/brute"] = 123'456'789'012ULL;
  return r;
}

void expect_same(const Record& a, const Record& b) {
  EXPECT_EQ(a.commit, b.commit);
  EXPECT_EQ(a.dirty, b.dirty);
  EXPECT_EQ(a.subject, b.subject);
  EXPECT_EQ(a.date, b.date);
  EXPECT_EQ(a.machine, b.machine);
  EXPECT_EQ(a.reference, b.reference);
  EXPECT_EQ(a.clock, b.clock);
  EXPECT_EQ(a.instructions, b.instructions);
  EXPECT_EQ(a.data, b.data);
  ASSERT_EQ(a.times.size(), b.times.size());
  for (const auto& [name, stat] : a.times) {
    const TimeStat& other = b.times.at(name);
    EXPECT_EQ(stat.median_ns, other.median_ns) << name;
    EXPECT_EQ(stat.mad_ns, other.mad_ns) << name;
    EXPECT_EQ(stat.samples_ns, other.samples_ns) << name;
  }
}

TEST_F(PerfHistory, RecordsRoundTripThroughTheFile) {
  const fs::path history = dir_ / "sub" / "history.jsonl";
  EXPECT_TRUE(read_history(history).empty());
  append_history(history, sample_record("aaaa1111"));
  append_history(history, sample_record("bbbb2222"));
  const std::vector<Record> back = read_history(history);
  ASSERT_EQ(back.size(), 2u);
  expect_same(back[0], sample_record("aaaa1111"));
  expect_same(back[1], sample_record("bbbb2222"));
  EXPECT_EQ(back[1].times.at("Search/brute/sliding/N:10/Q:1").samples_ns,
            (std::vector<double>{12.346, 12.5, 12.25}));
}

TEST_F(PerfHistory, AppendKeepsEarlierLinesByteForByte) {
  const std::string first = to_json(sample_record("aaaa1111")).dump() + "\n";
  const fs::path history = write("history.jsonl", first);
  append_history(history, sample_record("bbbb2222"));
  std::ifstream in(history);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line + "\n", first);
  // The new record is one more line, and the last.
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_NE(line.find("\"bbbb2222\""), std::string::npos) << line;
  EXPECT_FALSE(std::getline(in, line)) << line;
  const std::vector<Record> back = read_history(history);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].commit, "aaaa1111");
  EXPECT_EQ(back[1].commit, "bbbb2222");
}

TEST_F(PerfHistory, BadLineNamesFileAndLine) {
  const std::string good = to_json(sample_record("aaaa1111")).dump();
  const fs::path history = write("history.jsonl", good + "\n" + good + "\n{\"schema\": 1,\n");
  try {
    read_history(history);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), history);
    EXPECT_EQ(e.where(), "line 3");
  }
  const fs::path future = write("future.jsonl", R"({"schema": 99})"
                                                "\n");
  EXPECT_THROW(read_history(future), InputError);
}

TEST_F(PerfHistory, NumbersThatAreNoCountsAreErrorsNotUndefinedConversions) {
  nlohmann::json record = to_json(sample_record("aaaa1111"));
  record["instructions"]["Replay/brute"] = 8.5e83;  // found by fuzz_perf_history (UBSan)
  try {
    read_history(write("fraction.jsonl", record.dump() + "\n"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "line 1");
    EXPECT_NE(
        std::string(e.what()).find("instructions.Replay/brute: expected a non-negative integer"),
        std::string::npos)
        << e.what();
  }
  record = to_json(sample_record("aaaa1111"));
  record["schema"] = 1.5;
  EXPECT_THROW(read_history(write("schema.jsonl", record.dump() + "\n")), InputError);
}

TEST_F(PerfHistory, FindsRecordsByIndexAndCommit) {
  const std::vector<Record> h{sample_record("aaaa1111"), sample_record("bbbb2222"),
                              sample_record("aaaa3333")};
  EXPECT_EQ(find_record(h, "0"), 0u);
  EXPECT_EQ(find_record(h, "-1"), 2u);
  EXPECT_EQ(find_record(h, "-3"), 0u);
  EXPECT_EQ(find_record(h, "bbbb"), 1u);
  EXPECT_EQ(find_record(h, "aaaa"), 2u);  // the newest match
  EXPECT_THROW(find_record(h, "3"), UsageError);
  EXPECT_THROW(find_record(h, "cccc"), UsageError);
  EXPECT_THROW(find_record(h, "zz"), UsageError);
}

TEST_F(PerfHistory, ReadsGoogleBenchmarkIterationsOnly) {
  const fs::path json = write("bench.json", R"({
    "context": {"host_name": "box", "num_cpus": 2, "mhz_per_cpu": 2000,
                "caches": [{"type": "Data", "level": 1, "size": 32768, "num_sharing": 1}]},
    "benchmarks": [
      {"name": "Perf/ReferenceKernel", "run_name": "Perf/ReferenceKernel", "run_type": "iteration",
       "real_time": 2.0, "cpu_time": 2.0, "time_unit": "ms"},
      {"name": "Perf/ReferenceKernel", "run_name": "Perf/ReferenceKernel", "run_type": "iteration",
       "real_time": 4.0, "cpu_time": 4.0, "time_unit": "ms"},
      {"name": "Perf/ReferenceKernel_median", "run_name": "Perf/ReferenceKernel",
       "run_type": "aggregate", "aggregate_name": "median", "real_time": 3.0, "cpu_time": 3.0,
       "time_unit": "ms"},
      {"name": "Search/x", "run_name": "Search/x", "run_type": "iteration",
       "real_time": 7.5, "cpu_time": 7.0, "time_unit": "us", "label": "rec-0123abcd"},
      {"name": "Search/broken", "run_name": "Search/broken", "run_type": "iteration",
       "error_occurred": true, "error_message": "no data"}
    ]})");
  Record r;
  read_benchmark_json(json, r);
  ASSERT_EQ(r.times.size(), 2u);
  EXPECT_EQ(r.reference, kReferenceKernel);
  EXPECT_DOUBLE_EQ(r.times.at(kReferenceKernel).median_ns, 3e6);
  EXPECT_EQ(r.times.at(kReferenceKernel).samples_ns, (std::vector<double>{2e6, 4e6}));
  EXPECT_DOUBLE_EQ(r.times.at("Search/x").median_ns, 7000);  // cpu_time by default
  EXPECT_EQ(r.data, (std::map<std::string, std::string>{{"Search/x", "rec-0123abcd"}}));
  Record real;
  real.clock = "real";
  read_benchmark_json(json, real);
  EXPECT_DOUBLE_EQ(real.times.at("Search/x").median_ns, 7500);
  EXPECT_EQ(r.machine["benchmark"]["host_name"], "box");
  EXPECT_EQ(r.machine["benchmark"]["caches"][0], "L1 Data 32 KiB");

  EXPECT_THROW(read_benchmark_json(write("not.json", "{\"benchmarks\": 3}"), r), InputError);
  EXPECT_THROW(read_benchmark_json(write("bad.json", "{\"bench"), r), InputError);
}

// Google Benchmark writes non-finite counters as bare NaN / Infinity, which is not JSON.
TEST_F(PerfHistory, ReadsGoogleBenchmarkReportsWithNonFiniteCounters) {
  const fs::path json = write("nan.json", R"({"benchmarks": [
      {"name": "Search/x", "run_name": "Search/x", "run_type": "iteration",
       "real_time": 7.5, "cpu_time": 7.0, "time_unit": "us", "rate": -Infinity,
       "label": "NaN and Infinity in a \"string\" stay"},
      {"name": "Search/x_cv", "run_name": "Search/x", "run_type": "aggregate",
       "aggregate_name": "cv", "real_time": 0.1, "cpu_time": 0.1, "time_unit": "us",
       "rate": NaN, "points": Infinity}
    ]})");
  Record r;
  read_benchmark_json(json, r);
  ASSERT_EQ(r.times.size(), 1u);
  EXPECT_DOUBLE_EQ(r.times.at("Search/x").median_ns, 7000);
  EXPECT_THROW(read_benchmark_json(write("nan-bad.json", R"({"benchmarks": [NaX]})"), r),
               InputError);
  // Entries of the wrong JSON type are bad input too (found by fuzz_perf_history).
  for (const char* report :
       {R"({"benchmarks": [1]})", R"({"benchmarks": [], "context": {"caches": 5}})"})
    EXPECT_THROW(read_benchmark_json(write("wrong-type.json", report), r), InputError) << report;
}

TEST_F(PerfHistory, ReadsCallgrindTotals) {
  const fs::path out = write("callgrind.out",
                             "# callgrind format\nversion: 1\ncreator: callgrind-3.19.0\n"
                             "events: Ir\nfn=(1) main\n5 100\nsummary: 4242\n"
                             "totals: 4242\n");
  EXPECT_EQ(read_callgrind_total(out), 4242u);
  EXPECT_THROW(read_callgrind_total(write("empty.out", "events: Ir\n")), InputError);
}

}  // namespace
}  // namespace uavtrack::perf
