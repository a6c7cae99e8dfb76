#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "streamed_json.hpp"

namespace uavtrack::engine {
namespace {

using nlohmann::json;

JsonWriter dumped(const json& value) {
  return [value](std::ostream& out) { out << value.dump(); };
}

std::string written(const json& object, std::vector<std::pair<std::string, JsonWriter>> streamed) {
  std::ostringstream out;
  write_object(out, object, std::move(streamed));
  return out.str();
}

TEST(StreamedJson, MergesStreamedMembersInNlohmannsKeyOrder) {
  const json whole = {
      {"b", 1},     {"d", {{"x", 0.1}}}, {"a", "t\"ext"}, {"frames", nullptr}, {"z", json::array()},
      {"count", 3}, {"Upper", true}};
  json kept = whole;
  std::vector<std::pair<std::string, JsonWriter>> streamed;
  for (const char* key : {"z", "frames", "a", "Upper"}) {  // first, last, middle; unsorted
    streamed.emplace_back(key, dumped(whole[key]));
    kept.erase(key);
  }
  EXPECT_EQ(written(kept, std::move(streamed)), whole.dump());
}

TEST(StreamedJson, AnObjectWithNothingStreamedIsItsDump) {
  const json object = {{"k", {1, 2.5, nullptr}}, {"e", json::object()}};
  EXPECT_EQ(written(object, {}), object.dump());
  EXPECT_EQ(written(json::object(), {}), "{}");
  EXPECT_EQ(written(json::object(), {{"only", dumped(-0.0)}}), json({{"only", -0.0}}).dump());
}

TEST(StreamedJson, ArraysWriteEveryValueAsDumpDoes) {
  const json values = {0.1, 1e-7, 123456.789, -2, nullptr, 18446744073709551615ull, 1.0};
  std::ostringstream out;
  write_array(out, values.size(), [&](std::size_t k) { return values[k]; });
  EXPECT_EQ(out.str(), values.dump());
  std::ostringstream empty;
  write_array(empty, 0, [](std::size_t) { return json(1); });
  EXPECT_EQ(empty.str(), "[]");
}

}  // namespace
}  // namespace uavtrack::engine
