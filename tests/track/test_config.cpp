#include <gtest/gtest.h>

#include "uavtrack/core/error.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {
namespace {

std::string usage_error(const nlohmann::json& j) {
  try {
    config_from_json(j);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, JsonRoundTrips) {
  TrackerConfig c;
  c.filter = FilterKind::ekf;
  c.integration = {20, true};
  c.radius_m = 0.8;
  c.kf.sigma_a = 3;
  c.ekf.initial_yaw_sigma = 1.5;
  c.miss = MissPolicy::hold;
  c.backend = "nanoflann";
  c.search.kdtree_leaf_size = 16;
  EXPECT_EQ(to_json(config_from_json(to_json(c))), to_json(c));
}

TEST(Config, ReadsOnlyTheKeysGiven) {
  const TrackerConfig c = config_from_json(
      nlohmann::json::parse(R"({"integration": {"scans": 10}, "kf": {"sigma_z": 0.2}})"));
  EXPECT_EQ(c.integration.scans, 10);
  EXPECT_FALSE(c.integration.sliding);
  EXPECT_EQ(c.kf.sigma_z, 0.2);
  EXPECT_EQ(c.kf.sigma_a, KfParams{}.sigma_a);
  EXPECT_EQ(c.filter, FilterKind::kf);
}

TEST(Config, UnknownKeysAreNamed) {
  const std::string what =
      usage_error(nlohmann::json::parse(R"({"radius": 1, "kf": {"sigma_q": 1, "sigma_z": 0.1}})"));
  EXPECT_NE(what.find("radius"), std::string::npos) << what;
  EXPECT_NE(what.find("kf.sigma_q"), std::string::npos) << what;
  EXPECT_EQ(what.find("sigma_z"), std::string::npos) << what;
}

TEST(Config, WrongTypesAndValuesAreUsageErrors) {
  EXPECT_NE(usage_error(nlohmann::json::parse(R"({"radius_m": "big"})")).find("radius_m"),
            std::string::npos);
  EXPECT_NE(usage_error(nlohmann::json::parse(R"({"integration": {"scans": 0}})")).find("scans"),
            std::string::npos);
  EXPECT_NE(usage_error(nlohmann::json::parse(R"({"integration": {"scans": 2.5}})")).find("scans"),
            std::string::npos);
  EXPECT_NE(usage_error(nlohmann::json::parse(R"({"filter": "ukf"})")).find("ukf"),
            std::string::npos);
  EXPECT_NE(usage_error(nlohmann::json::parse(R"({"kf": 3})")).find("kf"), std::string::npos);
  EXPECT_NE(usage_error(nlohmann::json::parse("[1]")), "");
  EXPECT_NE(usage_error(nlohmann::json::parse(R"({"ekf": {"sigma_z": -1}})")).find("ekf.sigma_z"),
            std::string::npos);
}

TEST(Config, FilterNames) {
  for (const FilterKind k : {FilterKind::kf, FilterKind::ekf, FilterKind::cv})
    EXPECT_EQ(parse_filter(to_string(k)), k);
  EXPECT_THROW(parse_filter("KF"), UsageError);
  EXPECT_THROW(parse_miss_policy("coast"), UsageError);
}

}  // namespace
}  // namespace uavtrack
