// Every case of tests/data/evo-reference (computed by evo 1.36.5 itself): all statistics and
// the per-pose error array to 1e-9 relative.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "uavtrack/eval/ape.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;

fs::path reference_dir() {
  return fs::path(UAVTRACK_SOURCE_DIR) / "tests" / "data" / "evo-reference";
}

void expect_relative(double actual, double expected, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::max(std::abs(expected), 1e-300)) << what;
}

TEST(ApeEvoReference, EveryCaseMatchesEvo) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(reference_dir())) {
    if (!fs::exists(entry.path() / "expected.json")) continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    ++cases;
    std::ifstream in(entry.path() / "expected.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ApeOptions options;
    options.align = j["options"]["align"].get<bool>();
    options.correct_scale = j["options"]["correct_scale"].get<bool>();
    options.t_max_diff = j["options"]["t_max_diff"].get<double>();
    const ApeStats s =
        ape(read_tum(entry.path() / "ref.tum"), read_tum(entry.path() / "est.tum"), options);
    const nlohmann::json& e = j["expected"];
    ASSERT_EQ(s.matched, e["matched"].get<std::size_t>());
    for (const char* key : {"rmse", "mean", "median", "std", "min", "max", "sse"}) {
      const double actual = key == std::string("rmse")     ? s.rmse
                            : key == std::string("mean")   ? s.mean
                            : key == std::string("median") ? s.median
                            : key == std::string("std")    ? s.std
                            : key == std::string("min")    ? s.min
                            : key == std::string("max")    ? s.max
                                                           : s.sse;
      expect_relative(actual, e[key].get<double>(), key);
    }
    const auto errors = e["errors"].get<std::vector<double>>();
    ASSERT_EQ(s.errors.size(), errors.size());
    for (std::size_t i = 0; i < errors.size(); ++i)
      expect_relative(s.errors[i], errors[i], "errors[" + std::to_string(i) + "]");
  }
  EXPECT_GE(cases, 10);
}

}  // namespace
}  // namespace uavtrack
