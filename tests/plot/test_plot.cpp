// The plotting toolkit: boxplot statistics, ticks, text and PNG output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "uavtrack/plot/plot.hpp"
#include "uavtrack/plot/png.hpp"

namespace uavtrack::plot {
namespace {

TEST(BoxStats, TukeyQuartilesWhiskersAndOutliers) {
  // 1..9 and one far value: numpy's quantiles of the ten values.
  const BoxStats s = box_stats({9, 1, 8, 2, 7, 3, 6, 4, 5, 100});
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.mean, 14.5);
  EXPECT_DOUBLE_EQ(s.whisker_lo, 1);  // fences at -3.5 and 14.5
  EXPECT_DOUBLE_EQ(s.whisker_hi, 9);
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0], 100);
  EXPECT_EQ(s.count, 10u);
}

TEST(BoxStats, IgnoresNonFiniteValuesAndHandlesEmpty) {
  const BoxStats s = box_stats({NAN, 2.0, INFINITY});
  EXPECT_EQ(s.count, 1u);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_EQ(box_stats({}).count, 0u);
}

TEST(Ticks, LinearStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  const auto t = linear_ticks({0, 1}, 5);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[1].label, "0.2");
  EXPECT_EQ(t.back().label, "1.0");
  const auto big = linear_ticks({-30, 130}, 4);
  EXPECT_EQ(big.front().label, "0");
  EXPECT_EQ(big[1].label, "50");
}

TEST(Ticks, LogTicksAreDecadesOrOneTwoFive) {
  const auto wide = log_ticks({0.001, 10});
  ASSERT_EQ(wide.size(), 5u);
  EXPECT_EQ(wide.front().label, "0.001");
  EXPECT_EQ(wide.back().label, "10");
  const auto narrow = log_ticks({1.5, 60});
  std::vector<std::string> labels;
  for (const auto& t : narrow) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"2", "5", "10", "20", "50"}));
}

TEST(Text, RendersUnicodeInk) {
  const TextStyle style{16};
  const cv::Size size = text_size("APE σ [µs]", style);
  EXPECT_GT(size.width, 40);
  EXPECT_GT(size.height, 10);
  cv::Mat image(40, 200, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_text(image, "APE σ [µs]", {5, 5}, style);
  EXPECT_GT(cv::countNonZero(image.reshape(1) < 128), 20);
  // Vertical text is as tall as horizontal text is wide.
  cv::Mat tall(200, 40, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_text(tall, "APE", {5, 190}, style, Align::start, Align::end, true);
  EXPECT_GT(cv::countNonZero(tall.reshape(1) < 128), 10);
}

TEST(Figure, DrawsAxesAndDataIntoAPng) {
  Figure figure(400, 300);
  Axes axes(figure, figure.cell(1, 1, 0, 0));
  axes.title("t").x_label("x [m]").y_label("y [m]").x_range({0, 10}).y_range({0.1, 100}, true);
  axes.draw_frame();
  axes.line({0, 5, 10}, {0.1, 10, 100}, {palette::kVermillion, 2});
  const cv::Point2d p = axes.to_pixel(5, 10);
  EXPECT_NEAR(p.x, axes.plot_area().x + axes.plot_area().width / 2.0, 1.0);
  EXPECT_NEAR(p.y, axes.plot_area().y + axes.plot_area().height / 3.0, 1.0);  // 2 of 3 decades
  const cv::Vec3b ink = figure.image().at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
  EXPECT_LT(ink[0], 120);  // vermillion: little blue
  const auto png = figure.png();
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  EXPECT_EQ(png[3], 'G');
  // Lossless: read back, every pixel is the figure's (BGR order kept).
  const auto file = std::filesystem::path(::testing::TempDir()) / "plot-round-trip.png";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  const cv::Mat back = read_png(file);
  std::filesystem::remove(file);
  ASSERT_EQ(back.size(), figure.image().size());
  EXPECT_EQ(cv::norm(back, figure.image(), cv::NORM_INF), 0.0);
  EXPECT_TRUE(read_png(file).empty());  // gone: not a PNG
}

TEST(Ticks, NumbersRoundedForPeople) {
  EXPECT_EQ(rounded(46.83), "46.8");
  EXPECT_EQ(rounded(0.10123), "0.101");
  EXPECT_EQ(rounded(0.05672), "0.0567");
  EXPECT_EQ(rounded(1234.6), "1235");  // the integer part is kept whole
  EXPECT_EQ(rounded(-2.345), "-2.35");
  EXPECT_EQ(rounded(0), "0");
  EXPECT_EQ(rounded(0.5), "0.5");
  EXPECT_EQ(rounded(100), "100");
  EXPECT_EQ(rounded(NAN), "—");
}

TEST(Figure, KeepsEveryLegendEntryAndCountsReferenceBoxes) {
  Figure figure(600, 300);
  const int h =
      figure.legend_row({{"a", {palette::kBlue}, true}, {"b", {palette::kGrey}, false, true}}, 10);
  EXPECT_GT(h, 10);
  Axes axes(figure, figure.cell(1, 1, 0, 0, 40));
  axes.x_categories({"2", "5"}).y_range({0.01, 10}, true);
  axes.draw_frame();
  BoxStats s;
  s.whisker_lo = 0.05, s.q1 = 0.1, s.median = 0.2, s.q3 = 0.5, s.whisker_hi = 1, s.count = 1;
  const cv::Mat before = figure.image().clone();
  axes.reference_box(1, s, palette::kGrey);
  EXPECT_GT(cv::norm(before, figure.image(), cv::NORM_L1), 0);  // it drew something
  axes.legend({{"c", {palette::kGreen}}});
  ASSERT_EQ(figure.legend_entries().size(), 3u);
  EXPECT_EQ(figure.legend_entries()[1].label, "b");
  EXPECT_TRUE(figure.legend_entries()[1].hatched);
  EXPECT_EQ(figure.legend_entries()[2].label, "c");
  EXPECT_EQ(figure.reference_boxes(), 1u);
}

}  // namespace
}  // namespace uavtrack::plot
