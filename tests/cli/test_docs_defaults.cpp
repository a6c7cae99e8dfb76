// The tracker config example in docs/tracking.md shows the defaults: every filter parameter it
// lists must equal what TrackerConfig{} writes (it once said sigma_a = 2 where the code has 5).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "uavtrack/track/config.hpp"

namespace uavtrack {
namespace {

TEST(Docs, TrackingConfigExampleShowsTheDefaults) {
  std::ifstream in(std::filesystem::path(UAVTRACK_SOURCE_DIR) / "docs" / "tracking.md");
  const std::string doc{std::istreambuf_iterator<char>(in), {}};
  const std::size_t start = doc.find("```json\n{\"filter\"");
  ASSERT_NE(start, std::string::npos) << "the config example moved";
  const std::size_t body = doc.find('\n', start) + 1;
  const nlohmann::json example =
      nlohmann::json::parse(doc.substr(body, doc.find("```", body) - body));
  const nlohmann::json defaults = to_json(TrackerConfig{});
  int compared = 0;
  for (const char* filter : {"kf", "ekf", "imm"})
    for (const auto& [key, value] : example.at(filter).items()) {
      EXPECT_EQ(value, defaults.at(filter).at(key)) << filter << "." << key;
      ++compared;
    }
  EXPECT_GE(compared, 23);
}

}  // namespace
}  // namespace uavtrack
