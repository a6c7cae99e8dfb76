// The recording id is a content hash: results of an edited recording are never mixed with the
// original's, even when the edit keeps every count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/synthetic_recording.hpp"
#include "uavtrack/engine/plan.hpp"
#include "uavtrack/io/trajectory.hpp"

namespace uavtrack::engine {
namespace {
namespace fs = std::filesystem;

class RecordingIdTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::path(::testing::TempDir()) / ("uavtrack_recording_id_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Every edited copy is named like the original, so only the content can tell them apart.
  fs::path place(const std::string& variant) {
    fs::create_directories(root_ / variant);
    return root_ / variant / "rec";
  }
  static std::string id_of(const fs::path& dir) { return describe(Recording::open(dir)).id; }

  fs::path root_;
};

TEST_F(RecordingIdTest, TheSameContentGivesTheSameId) {
  testing_support::write_synthetic_recording(place("a"), 0.5, 7);
  testing_support::write_synthetic_recording(place("b"), 0.5, 7);
  EXPECT_EQ(id_of(place("a")), id_of(place("b")));
}

TEST_F(RecordingIdTest, AnEditedPointValueChangesTheId) {
  testing_support::write_synthetic_recording(place("a"), 0.5, 7);
  testing_support::write_synthetic_recording(place("b"), 0.5, 7, 0.001f);
  const Recording a = Recording::open(place("a")), b = Recording::open(place("b"));
  ASSERT_EQ(a.scan_count(), b.scan_count());
  ASSERT_EQ(a.point_count(), b.point_count());
  EXPECT_NE(describe(a).id, describe(b).id);
}

TEST_F(RecordingIdTest, AnEditedGroundTruthLineChangesTheId) {
  testing_support::write_synthetic_recording(place("a"), 0.5, 7);
  fs::copy(place("a"), place("b"), fs::copy_options::recursive);
  const fs::path gt = place("b") / "groundtruth.tum";
  Trajectory poses = read_tum(gt);
  poses.positions[poses.size() / 2].y() += 0.01;
  write_tum(gt, poses);
  EXPECT_EQ(Recording::open(place("b")).ground_truth().size(), poses.size());
  EXPECT_NE(id_of(place("a")), id_of(place("b")));
}

TEST_F(RecordingIdTest, TheContentIdIgnoresTheProvenanceAndNothingElse) {
  // A re-simulation by another build: the same bytes, another code in the provenance.
  testing_support::write_synthetic_recording(place("a"), 0.5, 7);
  fs::copy(place("a"), place("b"), fs::copy_options::recursive);
  const fs::path meta = place("b") / "recording.json";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(meta));
  j["provenance"]["code"] = "another build";
  std::ofstream(meta, std::ios::trunc) << j.dump(2);
  EXPECT_NE(id_of(place("a")), id_of(place("b")));
  EXPECT_EQ(content_id(Recording::open(place("a"))), content_id(Recording::open(place("b"))));
  testing_support::write_synthetic_recording(place("c"), 0.5, 7, 0.001f);
  EXPECT_NE(content_id(Recording::open(place("a"))), content_id(Recording::open(place("c"))));
  EXPECT_EQ(content_id(Recording::open(place("a"))).rfind("rec-", 0), 0u);
}

}  // namespace
}  // namespace uavtrack::engine
