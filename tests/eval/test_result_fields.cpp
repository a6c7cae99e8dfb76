// The result field lists (eval/result_fields.hpp): one list writes each JSON form, reads the run
// files back, and names the results.csv columns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

TrackQuality some_quality() {
  TrackQuality q;
  q.coverage = 0.75;
  q.loss_events = 2;
  q.time_to_first_loss_s = 3.5;
  q.detection_rate = 0.5;
  q.points_per_detection = 12.25;
  q.observable.coverage = 0.8;
  q.observable.observability = Observability::field_of_view_and_hits;
  q.observable.observable_s = 9.5;
  q.observable.reacquisitions = 3;
  q.observable.max_reacquire_s = 1.25;
  q.observable.lost_output_s = 0.5;
  q.observable.false_track_s = 0.25;
  return q;
}

TEST(ResultFields, EachFormLeavesOutWhatItDoesNotCarry) {
  ApeFigures a;
  a.sse = 4.0;
  EXPECT_EQ(results::write(a, results::Form::summary).at("sse"), 4.0);
  EXPECT_FALSE(results::write(a, results::Form::run_file).contains("sse"));  // never had it
  const TrackQuality q = some_quality();
  EXPECT_EQ(results::write(q, results::Form::run_file).at("detection_rate"), 0.5);
  const nlohmann::json judged = results::write(q, results::Form::trajectory);
  EXPECT_FALSE(judged.contains("detection_rate"));  // a TUM file has no frames to count
  EXPECT_FALSE(judged.contains("points_per_detection"));
  EXPECT_EQ(judged.at("observable").at("false_track_s"), 0.25);
}

TEST(ResultFields, ARunFileReadsBackAsWritten) {
  const TrackQuality q = some_quality();
  TrackQuality back;
  json_io::read(results::write(q, results::Form::run_file), "run.json", back, "quality");
  EXPECT_EQ(results::write(back, results::Form::summary),
            results::write(q, results::Form::summary));
}

TEST(ResultFields, AnUnknownResultKeyIsAnErrorNamingItsPath) {
  nlohmann::json j = results::write(some_quality(), results::Form::run_file);
  j["observable"]["coverge"] = 1;
  TrackQuality back;
  try {
    json_io::read(j, "run.json", back, "quality");
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quality.observable.coverge"), std::string::npos)
        << e.what();
  }
}

TEST(ResultFields, QualityOptionsWriteTheirNewKeysOnlyWhenSet) {
  // The sweeps' hashes hold the options: those from before max_age_s and hit_window_s were keys
  // must keep their bytes.
  QualityOptions q;
  EXPECT_EQ(json_io::write(q), (nlohmann::json{{"distance_m", 0.5}, {"loss_min_s", 0.5}}));
  q.max_age_s = 1.0;
  EXPECT_EQ(json_io::write(q).at("max_age_s"), 1.0);
  QualityOptions read;
  json_io::read(nlohmann::json{{"hit_window_s", 0.2}}, "sweep.json", read, "quality");
  EXPECT_EQ(read.hit_window_s, 0.2);
}

// Every metric a run writes and every evaluation option is named in docs/tracking.md (as `key`):
// a new field without its line in the docs fails here.
struct KeyLister {
  std::vector<std::string> keys;
  template <class T, class... Rules>
  void operator()(const char* key, const T& value, const Rules&...) {
    keys.emplace_back(key);
    if constexpr (json_io::detail::HasFields<const T>) fields(*this, value);
  }
};

TEST(ResultFields, EveryMetricAndOptionIsInTheDocs) {
  std::ifstream in(std::filesystem::path(UAVTRACK_SOURCE_DIR) / "docs" / "tracking.md");
  const std::string doc{std::istreambuf_iterator<char>(in), {}};
  ASSERT_FALSE(doc.empty());
  KeyLister all;
  const ApeFigures ape;
  const TrackQuality quality;
  const LatencyStats latency;
  const ApeOptions ape_options;
  const QualityOptions quality_options;  // the reader's view: every key, set or not
  fields(all, ape);
  fields(all, quality);
  fields(all, latency);
  fields(all, ape_options);
  fields(all, quality_options);
  EXPECT_GE(all.keys.size(), 30u);
  for (const std::string& key : all.keys)
    EXPECT_NE(doc.find("`" + key + "`"), std::string::npos) << key << " is not in docs/tracking.md";
}

}  // namespace
}  // namespace uavtrack
