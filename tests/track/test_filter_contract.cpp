// The contract every registered filter keeps (filter_registry.hpp), instantiated from the
// registry: a new filter's entry gets these tests without editing them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "lane.hpp"
#include "uavtrack/track/config.hpp"
#include "uavtrack/track/filter_registry.hpp"

namespace uavtrack {
namespace {

class FilterContract : public testing::TestWithParam<const FilterEntry*> {
 protected:
  std::unique_ptr<Filter> make(const Eigen::Vector3d& start) const {
    return GetParam()->make(FilterParams{}, 0.0, start);
  }
};

bool finite(const Eigen::MatrixXd& m) {
  return m.allFinite();
}

/// A target flying a curve at ~3 m/s, measured with 0.05 m noise, unseen in about one frame in
/// four: the measurements and which frames have one, the same for every filter.
struct Flight {
  std::vector<double> stamps;
  std::vector<Eigen::Vector3d> measured;
  std::vector<bool> seen;
};

Flight flight(int frames) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.05);
  std::uniform_real_distribution<double> uniform(0, 1);
  Flight f;
  for (int k = 1; k <= frames; ++k) {
    const double t = 0.02 * k;
    f.stamps.push_back(t);
    f.measured.emplace_back(3 * std::sin(t) + noise(rng), 3 * (1 - std::cos(t)) + noise(rng),
                            1 + 0.5 * t + noise(rng));
    f.seen.push_back(uniform(rng) > 0.25);
  }
  return f;
}

TEST_P(FilterContract, PredictsWhereItExtrapolatedAndMovesItsStamp) {
  auto filter = make({1, 2, 3});
  const Flight f = flight(60);
  for (std::size_t k = 0; k < f.stamps.size(); ++k) {
    const Eigen::Vector3d expected = filter->extrapolate(f.stamps[k]);
    const Eigen::Vector3d predicted = filter->predict(f.stamps[k]);
    EXPECT_LT((predicted - expected).norm(), 1e-9) << "frame " << k;
    EXPECT_EQ(filter->stamp(), f.stamps[k]);
    if (f.seen[k]) filter->update(f.measured[k]);
  }
}

TEST_P(FilterContract, AnUpdateMovesThePositionTowardTheMeasurement) {
  auto filter = make({0, 0, 0});
  const Eigen::Vector3d predicted = filter->predict(0.05);
  const Eigen::Vector3d z(0.3, -0.2, 0.1);
  filter->update(z);
  EXPECT_LT((filter->position() - z).norm(), (predicted - z).norm());
}

TEST_P(FilterContract, TheSameInputsGiveTheSameBits) {
  auto a = make({1, 2, 3});
  auto b = make({1, 2, 3});
  const Flight f = flight(80);
  for (std::size_t k = 0; k < f.stamps.size(); ++k) {
    EXPECT_EQ(a->predict(f.stamps[k]), b->predict(f.stamps[k]));
    if (f.seen[k]) {
      a->update(f.measured[k]);
      b->update(f.measured[k]);
    }
    EXPECT_EQ(a->position(), b->position()) << "frame " << k;
    EXPECT_EQ(a->position_covariance(f.stamps[k] + 0.02),
              b->position_covariance(f.stamps[k] + 0.02));
  }
}

TEST_P(FilterContract, AStepScaledByOneIsThePlainStep) {
  auto scaled = make({1, 2, 3});
  auto plain = make({1, 2, 3});
  const Flight f = flight(40);
  for (std::size_t k = 0; k < f.stamps.size(); ++k) {
    EXPECT_EQ(scaled->predict_scaled(f.stamps[k], 1.0), plain->predict(f.stamps[k]));
    if (f.seen[k]) {
      scaled->update_scaled(f.measured[k], 1.0);
      plain->update(f.measured[k]);
    }
    EXPECT_EQ(scaled->position(), plain->position()) << "frame " << k;
  }
}

TEST_P(FilterContract, ALargerNoiseScaleNeverShrinksTheUncertainty) {
  auto wide = make({1, 2, 3});
  auto plain = make({1, 2, 3});
  wide->predict_scaled(0.1, 3.0);
  plain->predict(0.1);
  EXPECT_GE(wide->position_covariance(0.1).trace(), plain->position_covariance(0.1).trace());
  EXPECT_EQ(wide->position(), plain->position());  // the scale moves no state
}

TEST_P(FilterContract, TheLoopsHoldPutsThePositionBackAndKeepsTheGrownUncertainty) {
  auto filter = make({0, 0, 0});
  const Flight f = flight(20);
  for (std::size_t k = 0; k < f.stamps.size(); ++k) {
    filter->predict(f.stamps[k]);
    filter->update(f.measured[k]);
  }
  const Eigen::Vector3d before = filter->position();
  const double variance = filter->position_covariance(filter->stamp()).trace();
  detail::MissHold hold(MissPolicy::hold);  // lane.hpp: miss "hold", the same for every filter
  hold.before_predict(*filter);
  filter->predict(f.stamps.back() + 0.5);
  hold.missed(*filter);
  EXPECT_EQ(filter->position(), before);
  EXPECT_GE(filter->position_covariance(filter->stamp()).trace(), variance);
}

TEST_P(FilterContract, LongRunsWithGapsStayFinite) {
  auto filter = make({-5, 4, 2});
  const Flight f = flight(400);
  for (std::size_t k = 0; k < f.stamps.size(); ++k) {
    // Gaps of a second every 100 frames: a filter must coast through them without blowing up.
    const double t = f.stamps[k] + static_cast<double>(k / 100);
    ASSERT_TRUE(finite(filter->predict(t))) << "frame " << k;
    if (f.seen[k] && k % 100 > 10) filter->update(f.measured[k]);
    ASSERT_TRUE(finite(filter->position())) << "frame " << k;
    ASSERT_TRUE(finite(filter->extrapolate(t + 0.5))) << "frame " << k;
    const Eigen::Matrix3d P = filter->position_covariance(t + 0.5);
    ASSERT_TRUE(finite(P)) << "frame " << k;
    EXPECT_GE(P.diagonal().minCoeff(), 0) << "frame " << k;
  }
}

TEST_P(FilterContract, ItsNameIsReadAndWrittenThroughTheRegistry) {
  const FilterEntry& entry = *GetParam();
  EXPECT_EQ(parse_filter(std::string(entry.name)), entry.kind);
  EXPECT_EQ(to_string(entry.kind), entry.name);
  EXPECT_EQ(&filter_entry(entry.kind), &entry);
  EXPECT_FALSE(entry.help.empty());
  TrackerConfig c;
  c.filter = entry.kind;
  EXPECT_EQ(config_from_json(to_json(c)).filter, entry.kind);
  EXPECT_NE(filter_names_help().find(entry.name), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Registered, FilterContract, testing::ValuesIn(filter_entries()),
                         [](const auto& info) {
                           std::string name(info.param->name);
                           std::erase(name, '-');
                           return name;
                         });

TEST(FilterRegistry, NamesEveryFilterOnce) {
  std::vector<std::string> names;
  for (const FilterEntry* f : filter_entries()) names.emplace_back(f->name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::unique(names.begin(), names.end()), names.end());
  EXPECT_EQ(filter_names_help(","), "kf,ekf,cv,cv-ekf,imm,cv-naive");
  EXPECT_THROW(parse_filter("KF"), UsageError);
}

}  // namespace
}  // namespace uavtrack
