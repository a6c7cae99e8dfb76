#include <gtest/gtest.h>

#include <optional>
#include <utility>
#include <vector>

#include "uavtrack/io/scan.hpp"

namespace uavtrack {
namespace {

PointRecord point(float x, std::uint32_t offset) {
  return {x,     2 * x, -x, static_cast<std::uint8_t>(x), 3, static_cast<std::uint8_t>(offset % 6),
          offset};
}
PointRecord no_return(std::uint32_t offset) {
  return {0, 0, 0, 0, 0, 1, offset};
}

std::vector<ScanView> views(const std::vector<ScanBuffer>& buffers) {
  std::vector<ScanView> out;
  for (const ScanBuffer& b : buffers) out.push_back(b.view());
  return out;
}

// Scan 0: returns with no-returns between them; scan 1: nothing but no-returns; scan 2: one
// point near (not at) the origin, which is a return.
std::vector<ScanBuffer> flagged_scans() {
  std::vector<ScanBuffer> scans(3);
  for (std::size_t k = 0; k < scans.size(); ++k) scans[k].start_ns = 1000 + 10 * k;
  for (const PointRecord& p :
       {no_return(0), point(1, 1), no_return(2), point(2, 3), point(3, 4), no_return(5)})
    scans[0].push_back(p);
  scans[1].push_back(no_return(0));
  scans[1].push_back(no_return(1));
  scans[2].push_back({0, 0, 1e-30f, 7, 0, 2, 9});
  return scans;
}

TEST(ReturnScans, DropsExactlyTheNoReturnShotsAndKeepsEveryColumnInOrder) {
  const std::vector<ScanBuffer> buffers = flagged_scans();
  const std::vector<ScanView> raw = views(buffers);
  const ReturnScans returns(raw);
  EXPECT_EQ(returns.dropped(), 5u);
  const auto scans = returns.scans();
  ASSERT_EQ(scans.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(scans[k].start_ns, raw[k].start_ns);
  ASSERT_EQ(scans[0].size(), 3u);
  const PointRecord want[] = {point(1, 1), point(2, 3), point(3, 4)};
  for (std::size_t i = 0; i < 3; ++i) {
    const PointRecord got = scans[0].point(i);
    EXPECT_EQ(got.x, want[i].x);
    EXPECT_EQ(got.y, want[i].y);
    EXPECT_EQ(got.z, want[i].z);
    EXPECT_EQ(got.reflectivity, want[i].reflectivity);
    EXPECT_EQ(got.tag, want[i].tag);
    EXPECT_EQ(got.line, want[i].line);
    EXPECT_EQ(got.offset_ns, want[i].offset_ns);
  }
  // The last shots were no-returns: the scans still end when the sensor's scan ended.
  EXPECT_EQ(scans[0].last_shot_offset_ns, std::optional<std::uint32_t>(5));
  EXPECT_EQ(scans[1].last_shot_offset_ns, std::optional<std::uint32_t>(1));
  EXPECT_FALSE(scans[2].last_shot_offset_ns);  // nothing dropped there
  EXPECT_TRUE(scans[1].empty());  // an all-sky scan stays, empty, in its place
  ASSERT_EQ(scans[2].size(), 1u);
  EXPECT_EQ(scans[2].point(0).offset_ns, 9u);
  for (const ScanView& s : scans) {  // every column as long as x
    EXPECT_EQ(s.y.size(), s.size());
    EXPECT_EQ(s.z.size(), s.size());
    EXPECT_EQ(s.offset_ns.size(), s.size());
    EXPECT_EQ(s.reflectivity.size(), s.size());
    EXPECT_EQ(s.tag.size(), s.size());
    EXPECT_EQ(s.line.size(), s.size());
  }
}

TEST(ReturnScans, StaysValidWhenMovedAndOutlivesItsInputViews) {
  const std::vector<ScanBuffer> buffers = flagged_scans();
  std::optional<ReturnScans> kept;
  {
    const std::vector<ScanView> raw = views(buffers);
    ReturnScans returns(raw);
    kept.emplace(std::move(returns));
  }
  ASSERT_EQ(kept->scans()[0].size(), 3u);
  EXPECT_EQ(kept->scans()[0].x[2], 3.0f);
  EXPECT_EQ(kept->scans()[0].line[2], 4u);
}

TEST(ReturnScans, ScansWithoutNoReturnsAreViewedInPlace) {
  std::vector<ScanBuffer> buffers(2);
  buffers[0].push_back(point(1, 0));
  buffers[1].push_back(point(2, 0));
  const std::vector<ScanView> raw = views(buffers);
  const ReturnScans returns(raw);
  EXPECT_EQ(returns.dropped(), 0u);
  ASSERT_EQ(returns.scans().size(), 2u);
  EXPECT_EQ(returns.scans()[0].x.data(), buffers[0].x.data());
  EXPECT_EQ(returns.scans()[1].offset_ns.data(), buffers[1].offset_ns.data());
}

TEST(ReturnScans, NoScansGiveNoScans) {
  const ReturnScans returns(std::span<const ScanView>{});
  EXPECT_TRUE(returns.scans().empty());
  EXPECT_EQ(returns.dropped(), 0u);
}

}  // namespace
}  // namespace uavtrack
