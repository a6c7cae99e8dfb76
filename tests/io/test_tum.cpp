// TUM trajectories with evo's rules.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/trajectory.hpp"

namespace uavtrack {
namespace {

using ::testing::HasSubstr;

std::string parse_error(std::string_view text) {
  try {
    parse_tum(text, "traj.tum");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "traj.tum");
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

constexpr const char* kGood = "1.0 0 0 0 0 0 0 1\n";

TEST(Tum, ParsesRowsCommentsAndBlankLines) {
  const Trajectory t = parse_tum(
      "# timestamp tx ty tz qx qy qz qw\n"
      "1690461928.4634039 1.5 -2.25 3e-3 0 0 0.70710678118654757 0.70710678118654757\n"
      "\n"
      "1690461928.5 +1 2 3 0 0 0 1\r\n",
      "traj.tum");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.stamps[0], 1690461928.4634039);
  EXPECT_EQ(t.positions[0], Eigen::Vector3d(1.5, -2.25, 3e-3));
  EXPECT_NEAR(t.orientations[0].z(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(t.orientations[1].w(), 1.0);
  EXPECT_EQ(t.positions[1].x(), 1.0);
}

TEST(Tum, SevenOrNineFields) {
  const std::string seven = parse_error(std::string(kGood) + "2.0 0 0 0 0 0 1\n");
  EXPECT_THAT(seven, HasSubstr("traj.tum: line 2: expected 8 space-separated fields"));
  EXPECT_THAT(seven, HasSubstr("found 7"));
  EXPECT_THAT(parse_error("2.0 0 0 0 0 0 0 1 5\n"), HasSubstr("traj.tum: line 1: expected 8"));
  EXPECT_THAT(parse_error("2.0 0 0 0 0 0 0 1 5\n"), HasSubstr("found 9"));
}

TEST(Tum, TrailingLeadingOrDoubleSpace) {
  EXPECT_THAT(parse_error("2.0 0 0 0 0 0 0 1 \n"),
              HasSubstr("traj.tum: line 1: expected 8 space-separated fields"));
  EXPECT_THAT(parse_error(std::string(kGood) + " 2.0 0 0 0 0 0 0 1\n"),
              HasSubstr("traj.tum: line 2: empty first field"));
  EXPECT_THAT(parse_error("2.0 0  0 0 0 0 0 1\n"), HasSubstr("line 1: empty field 'ty'"));
  EXPECT_THAT(parse_error("2.0\t0 0 0 0 0 0 1\n"), HasSubstr("line 1: "));
}

TEST(Tum, NonIncreasingStamps) {
  EXPECT_THAT(parse_error(std::string(kGood) + kGood),
              HasSubstr("traj.tum: line 2: timestamp 1.0 does not increase (previous 1)"));
  EXPECT_THAT(parse_error("# c\n2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"),
              HasSubstr("traj.tum: line 3: timestamp 1 does not increase"));
}

TEST(Tum, NonUnitQuaternion) {
  EXPECT_THAT(parse_error("1 0 0 0 0 0 0 1.01\n"),
              HasSubstr("traj.tum: line 1: quaternion (qx qy qz qw) is not unit: norm 1.01"));
  EXPECT_THAT(parse_error("1 0 0 0 0 0 0 0\n"), HasSubstr("line 1: quaternion"));
  // Within the 1e-3 tolerance: accepted and normalised.
  const Trajectory t = parse_tum("1 0 0 0 0 0 0 1.0005\n", "traj.tum");
  EXPECT_NEAR(t.orientations[0].norm(), 1.0, 1e-15);
}

TEST(Tum, UnparsableNumbers) {
  EXPECT_THAT(parse_error("1 0 abc 0 0 0 0 1\n"),
              HasSubstr("traj.tum: line 1: field 'ty': not a number: 'abc'"));
  EXPECT_THAT(parse_error("1 0 0 nan 0 0 0 1\n"), HasSubstr("line 1: field 'tz': not finite"));
  EXPECT_THAT(parse_error("1 0 0 1.5x 0 0 0 1\n"), HasSubstr("not a number: '1.5x'"));
}

TEST(Tum, HugeFiniteValuesAreOutOfRange) {
  // Issue 25 #10: positions of 1e308 passed the finiteness check and made APE inf.
  EXPECT_EQ(parse_error(std::string(kGood) + "2 1e308 0 0 0 0 0 1\n"),
            "traj.tum: line 2: field 'tx': beyond +-1e+07 m: 1e+308");
  EXPECT_EQ(parse_error("1 0 0 -2e7 0 0 0 1\n"),
            "traj.tum: line 1: field 'tz': beyond +-1e+07 m: -2e+07");
  EXPECT_THAT(parse_error("1e300 0 0 0 0 0 0 1\n"),
              HasSubstr("line 1: field 'timestamp': beyond the recording clock's"));
  // The largest stamps and coordinates still read (UTM northings, 2^62 ns).
  EXPECT_EQ(parse_tum("4611686018 0 9999999 -1e7 0 0 0 1\n", "traj.tum").size(), 1u);
  Trajectory far;
  far.push_back(1.0, {2e7, 0, 0});
  EXPECT_THROW(format_tum(far), std::invalid_argument) << "the writer refuses it too";
}

TEST(Tum, WriteThenReadIsBitForBit) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> any(-100.0, 100.0);
  Trajectory t;
  double stamp = 1690461928.4634039;
  for (int i = 0; i < 500; ++i) {
    stamp = std::nextafter(stamp + 0.01 * std::abs(any(rng)) / 100.0, 2e9);
    t.push_back(stamp, {any(rng), any(rng) * 1e-9, any(rng) * 1e4},  // 1e4: within 1e7 m
                Eigen::Quaterniond(any(rng), any(rng), any(rng), any(rng)).normalized());
  }
  const auto path = std::filesystem::path(::testing::TempDir()) / "uavtrack_roundtrip.tum";
  write_tum(path, t);
  const Trajectory back = read_tum(path);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(back.stamps[i], t.stamps[i]);
    EXPECT_EQ(back.positions[i], t.positions[i]);
    EXPECT_EQ(back.orientations[i].coeffs(), t.orientations[i].coeffs());
  }
  std::filesystem::remove(path);
}

TEST(Tum, FormatIsEvoCompatible) {
  Trajectory t;
  t.push_back(0.5, {1, -2, 0.1});
  EXPECT_EQ(format_tum(t), "0.5 1 -2 0.1 0 0 0 1\n");
}

TEST(Tum, RefusesToWriteWhatItCannotRead) {
  Trajectory t;
  t.push_back(1.0, {0, 0, 0});
  t.push_back(1.0, {0, 0, 0});
  EXPECT_THROW(format_tum(t), std::invalid_argument);
  Trajectory nan;
  nan.push_back(1.0, {0, std::nan(""), 0});
  EXPECT_THROW(format_tum(nan), std::invalid_argument);
  const auto path = std::filesystem::path(::testing::TempDir()) / "uavtrack_never.tum";
  EXPECT_THROW(write_tum(path, t), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path)) << "nothing partial written";
}

TEST(Tum, MissingFile) {
  try {
    read_tum("/nonexistent/dir/x.tum");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/x.tum: open: "));
  }
}

}  // namespace
}  // namespace uavtrack
