#include "uavtrack/plot/plot.hpp"

#include "uavtrack/plot/png.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "draw.hpp"

namespace uavtrack::plot {

using namespace detail;

Axes::Axes(Figure& figure, cv::Rect outer) : figure_(figure), outer_(outer) {
  layout();
}

void Axes::layout() {
  const int left = y_label_.empty() ? 52 : 70;
  const int top = title_.empty() ? 12 : 32;
  const int bottom = x_label_.empty() ? 30 : 50;
  const int right = 16 + right_room_;
  plot_ = cv::Rect(outer_.x + left, outer_.y + top, std::max(outer_.width - left - right, 10),
                   std::max(outer_.height - top - bottom, 10));
}

Axes& Axes::title(std::string text) {
  title_ = std::move(text);
  layout();
  return *this;
}
Axes& Axes::x_label(std::string text) {
  x_label_ = std::move(text);
  layout();
  return *this;
}
Axes& Axes::y_label(std::string text) {
  y_label_ = std::move(text);
  layout();
  return *this;
}
Axes& Axes::reserve_right(int px) {
  right_room_ = px;
  layout();
  return *this;
}
Axes& Axes::x_range(Range r, bool log) {
  x_ = r;
  x_log_ = log;
  return *this;
}
Axes& Axes::y_range(Range r, bool log) {
  y_ = r;
  y_log_ = log;
  return *this;
}
Axes& Axes::x_categories(std::vector<std::string> labels) {
  categories_ = std::move(labels);
  x_ = {0.5, static_cast<double>(categories_.size()) + 0.5};
  x_log_ = false;
  return *this;
}

Axes& Axes::equal_aspect() {
  const double sx = (x_.hi - x_.lo) / plot_.width, sy = (y_.hi - y_.lo) / plot_.height;
  if (sx > sy) {
    const double c = (y_.lo + y_.hi) / 2, h = sx * plot_.height / 2;
    y_ = {c - h, c + h};
  } else {
    const double c = (x_.lo + x_.hi) / 2, h = sy * plot_.width / 2;
    x_ = {c - h, c + h};
  }
  return *this;
}

double Axes::map(double v, Range r, bool log, double p0, double p1) const {
  if (log) {
    if (!(v > 0)) return std::nan("");
    v = std::log10(v);
    r = {std::log10(r.lo), std::log10(r.hi)};
  }
  return p0 + (v - r.lo) / (r.hi - r.lo) * (p1 - p0);
}

cv::Point2d Axes::to_pixel(double x, double y) const {
  return {map(x, x_, x_log_, plot_.x, plot_.x + plot_.width),
          map(y, y_, y_log_, plot_.y + plot_.height, plot_.y)};
}

bool Axes::in_plot(double x, double y) const {
  const cv::Point2d p = to_pixel(x, y);
  return p.x >= plot_.x - 0.5 && p.x <= plot_.x + plot_.width + 0.5 && p.y >= plot_.y - 0.5 &&
         p.y <= plot_.y + plot_.height + 0.5;
}

void Axes::draw_frame() {
  cv::Mat& img = figure_.image();
  const int x0 = plot_.x, x1 = plot_.x + plot_.width, y0 = plot_.y, y1 = plot_.y + plot_.height;
  std::vector<Tick> xt;
  if (!categories_.empty()) {
    for (std::size_t i = 0; i < categories_.size(); ++i)
      xt.push_back({static_cast<double>(i + 1), categories_[i]});
  } else {
    xt = x_log_ ? log_ticks(x_) : linear_ticks(x_, std::max(3, plot_.width / 90));
  }
  const auto yt = y_log_ ? log_ticks(y_) : linear_ticks(y_, std::max(3, plot_.height / 60));
  for (const Tick& t : yt) {
    const int y = static_cast<int>(std::lround(to_pixel(x_.lo, t.value).y));
    if (y < y0 || y > y1) continue;
    cv::line(img, {x0, y}, {x1, y}, kGridColour.bgr(), 1);
    cv::line(img, {x0 - 4, y}, {x0, y}, kFrameColour.bgr(), 1);
    draw_text(img, t.label, {x0 - 7, y}, kTickStyle, Align::end, Align::centre);
  }
  for (const Tick& t : xt) {
    const int x = static_cast<int>(std::lround(to_pixel(t.value, y_log_ ? y_.lo : y_.lo).x));
    if (x < x0 || x > x1) continue;
    if (categories_.empty()) cv::line(img, {x, y0}, {x, y1}, kGridColour.bgr(), 1);
    cv::line(img, {x, y1}, {x, y1 + 4}, kFrameColour.bgr(), 1);
    draw_text(img, t.label, {x, y1 + 7}, kTickStyle, Align::centre, Align::start);
  }
  cv::rectangle(img, {x0, y0}, {x1, y1}, kFrameColour.bgr(), 1);
  if (!title_.empty())
    draw_text(img, title_, {(x0 + x1) / 2, outer_.y + 6}, kTitleStyle, Align::centre, Align::start);
  if (!x_label_.empty())
    draw_text(img, x_label_, {(x0 + x1) / 2, y1 + 26}, kLabelStyle, Align::centre, Align::start);
  if (!y_label_.empty())
    draw_text(img, y_label_, {outer_.x + 4, (y0 + y1) / 2}, kLabelStyle, Align::start,
              Align::centre, true);
}

void Axes::line(const std::vector<double>& xs, const std::vector<double>& ys,
                const LineStyle& style) {
  cv::Mat roi = figure_.image()(plot_);
  const cv::Point2d origin(plot_.x, plot_.y);
  std::vector<cv::Point2d> run;
  auto flush = [&] {
    draw_polyline(roi, run, style);
    run.clear();
  };
  for (std::size_t i = 0; i < std::min(xs.size(), ys.size()); ++i) {
    const cv::Point2d p = to_pixel(xs[i], ys[i]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      flush();
      continue;
    }
    run.push_back(p - origin);
  }
  flush();
  if (style.marker != Marker::none) markers(xs, ys, style);
}

void Axes::markers(const std::vector<double>& xs, const std::vector<double>& ys,
                   const LineStyle& style) {
  cv::Mat roi = figure_.image()(plot_);
  const cv::Point2d origin(plot_.x, plot_.y);
  for (std::size_t i = 0; i < std::min(xs.size(), ys.size()); ++i) {
    const cv::Point2d p = to_pixel(xs[i], ys[i]);
    if (std::isfinite(p.x) && std::isfinite(p.y))
      draw_marker(roi, p - origin, style.marker, style.marker_px, style.colour, true);
  }
}

void Axes::scatter(const std::vector<double>& xs, const std::vector<double>& ys,
                   const std::vector<double>& values, Range value_range, double radius_px) {
  cv::Mat roi = figure_.image()(plot_);
  const cv::Point2d origin(plot_.x, plot_.y);
  const std::size_t n = std::min({xs.size(), ys.size(), values.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d p = to_pixel(xs[i], ys[i]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(values[i])) continue;
    const double t = (values[i] - value_range.lo) / (value_range.hi - value_range.lo);
    draw_marker(roi, p - origin, Marker::circle, radius_px, viridis(t), true);
  }
}

void Axes::hline(double y, Colour colour, double width, bool dashed) {
  line({x_.lo, x_.hi}, {y, y}, LineStyle{colour, width, Marker::none, 0, dashed});
}

void Axes::text(double x, double y, const std::string& s, const TextStyle& style, Align h,
                Align v) {
  const cv::Point2d p = to_pixel(x, y);
  if (std::isfinite(p.x) && std::isfinite(p.y))
    draw_text(figure_.image(), s, {static_cast<int>(p.x), static_cast<int>(p.y)}, style, h, v);
}

// ---------------------------------------------------------------------------------------------

Figure::Figure(int width, int height) : image_(height, width, CV_8UC3, cv::Scalar(255, 255, 255)) {}

cv::Rect Figure::cell(int rows, int cols, int r, int c, int top) const {
  const int w = image_.cols / cols, h = (image_.rows - top) / rows;
  return {c * w, top + r * h, w, h};
}

void Figure::suptitle(const std::string& text) {
  draw_text(image_, text, {image_.cols / 2, 8}, TextStyle{18, palette::kInk.bgr(), true},
            Align::centre, Align::start);
}

std::vector<unsigned char> Figure::png() const {
  return encode_png(image_);
}

}  // namespace uavtrack::plot
