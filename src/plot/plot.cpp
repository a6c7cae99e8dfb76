#include "uavtrack/plot/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace uavtrack::plot {
namespace {

constexpr int kShift = 3;  // sub-pixel bits for OpenCV's anti-aliased drawing
constexpr double kSub = 1 << kShift;
const TextStyle kTickStyle{12, palette::kInk.bgr(), false};
const TextStyle kLabelStyle{13, palette::kInk.bgr(), false};
const TextStyle kTitleStyle{15, palette::kInk.bgr(), true};
const Colour kGridColour{228, 228, 228};
const Colour kFrameColour{90, 90, 90};

cv::Point sub(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kSub)), static_cast<int>(std::lround(p.y * kSub))};
}

int thickness(double width) {
  return std::max(1, static_cast<int>(std::lround(width)));
}

std::string format_number(double v, int decimals) {
  if (std::abs(v) < 1e-12) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::max(decimals, 0), v);
  return buffer;
}

std::string format_log(double v) {
  const double e = std::log10(v);
  if (e >= 5 || e < -4) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0e", v);
    return buffer;
  }
  return format_number(v, std::max(0, static_cast<int>(std::ceil(-e - 1e-9))));
}

void draw_marker(cv::Mat& m, cv::Point2d c, Marker marker, double r, Colour colour, bool filled) {
  const cv::Scalar bgr = colour.bgr();
  const int t = filled ? cv::FILLED : 1;
  switch (marker) {
    case Marker::none:
      return;
    case Marker::circle:
      cv::circle(m, sub(c), static_cast<int>(std::lround(r * kSub)), bgr, t, cv::LINE_AA, kShift);
      return;
    case Marker::square:
      cv::rectangle(m, sub(c - cv::Point2d(r, r)), sub(c + cv::Point2d(r, r)), bgr, t, cv::LINE_AA,
                    kShift);
      return;
    case Marker::cross:
      cv::line(m, sub(c - cv::Point2d(r, r)), sub(c + cv::Point2d(r, r)), bgr, 2, cv::LINE_AA,
               kShift);
      cv::line(m, sub(c + cv::Point2d(-r, r)), sub(c + cv::Point2d(r, -r)), bgr, 2, cv::LINE_AA,
               kShift);
      return;
    case Marker::triangle:
    case Marker::diamond: {
      std::vector<cv::Point> pts;
      if (marker == Marker::triangle)
        pts = {sub(c + cv::Point2d(0, -1.2 * r)), sub(c + cv::Point2d(1.1 * r, 0.8 * r)),
               sub(c + cv::Point2d(-1.1 * r, 0.8 * r))};
      else
        pts = {sub(c + cv::Point2d(0, -1.3 * r)), sub(c + cv::Point2d(r, 0)),
               sub(c + cv::Point2d(0, 1.3 * r)), sub(c + cv::Point2d(-r, 0))};
      if (filled)
        cv::fillConvexPoly(m, pts, bgr, cv::LINE_AA, kShift);
      else
        cv::polylines(m, pts, true, bgr, 1, cv::LINE_AA, kShift);
      return;
    }
  }
}

// A polyline in pixels; dashed lines are cut into 7-on / 4-off pieces along their length.
void draw_polyline(cv::Mat& m, const std::vector<cv::Point2d>& pts, const LineStyle& style) {
  const cv::Scalar bgr = style.colour.bgr();
  const int t = thickness(style.width);
  if (!style.dashed) {
    for (std::size_t i = 1; i < pts.size(); ++i)
      cv::line(m, sub(pts[i - 1]), sub(pts[i]), bgr, t, cv::LINE_AA, kShift);
    return;
  }
  constexpr double kOn = 7, kPeriod = 11;
  double phase = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d d = pts[i] - pts[i - 1];
    const double length = std::hypot(d.x, d.y);
    double s = 0;
    while (s < length) {
      const double in_period = std::fmod(phase + s, kPeriod);
      const double step = in_period < kOn ? kOn - in_period : kPeriod - in_period;
      const double e = std::min(length, s + step);
      if (in_period < kOn)
        cv::line(m, sub(pts[i - 1] + d * (s / length)), sub(pts[i - 1] + d * (e / length)), bgr, t,
                 cv::LINE_AA, kShift);
      s = e;
    }
    phase = std::fmod(phase + length, kPeriod);
  }
}

}  // namespace

Range padded(double lo, double hi, double margin) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0, 1};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) {
    const double d = std::max(std::abs(lo) * 0.1, 1e-3);
    return {lo - d, hi + d};
  }
  const double d = (hi - lo) * margin;
  return {lo - d, hi + d};
}

std::vector<Tick> linear_ticks(Range r, int target) {
  const double span = r.hi - r.lo;
  if (!(span > 0)) return {};
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * magnitude >= raw) {
      step = f * magnitude;
      break;
    }
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::vector<Tick> ticks;
  for (double v = std::ceil(r.lo / step - 1e-9) * step; v <= r.hi + step * 1e-9; v += step)
    ticks.push_back({v, format_number(v, decimals)});
  return ticks;
}

std::vector<Tick> log_ticks(Range r) {
  std::vector<Tick> ticks;
  if (!(r.lo > 0) || !(r.hi > r.lo)) return ticks;
  const int e0 = static_cast<int>(std::floor(std::log10(r.lo)));
  const int e1 = static_cast<int>(std::ceil(std::log10(r.hi)));
  const bool fine = e1 - e0 <= 2;
  for (int e = e0; e <= e1; ++e)
    for (double f : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = f * std::pow(10.0, e);
      if (v >= r.lo * (1 - 1e-9) && v <= r.hi * (1 + 1e-9)) ticks.push_back({v, format_log(v)});
    }
  return ticks;
}

// ---------------------------------------------------------------------------------------------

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

void Axes::boxplot(double x, const BoxStats& s, Colour colour, double width) {
  if (s.count == 0) return;
  cv::Mat roi = figure_.image()(plot_);
  const cv::Point2d o(plot_.x, plot_.y);
  auto at = [&](double px, double py) { return to_pixel(px, py) - o; };
  const double h = width / 2;
  const Colour dark = colour.mixed(palette::kBlack, 0.35);
  for (double v : s.outliers)
    draw_marker(roi, at(x, v), Marker::circle, 1.8, colour.lighter(0.25), false);
  auto seg = [&](cv::Point2d a, cv::Point2d b, Colour c, int t) {
    if (std::isfinite(a.y) && std::isfinite(b.y))
      cv::line(roi, sub(a), sub(b), c.bgr(), t, cv::LINE_AA, kShift);
  };
  seg(at(x, s.whisker_lo), at(x, s.q1), dark, 1);
  seg(at(x, s.q3), at(x, s.whisker_hi), dark, 1);
  seg(at(x - h / 2, s.whisker_lo), at(x + h / 2, s.whisker_lo), dark, 1);
  seg(at(x - h / 2, s.whisker_hi), at(x + h / 2, s.whisker_hi), dark, 1);
  const cv::Point2d a = at(x - h, s.q3), b = at(x + h, s.q1);
  if (std::isfinite(a.y) && std::isfinite(b.y)) {
    cv::rectangle(roi, sub(a), sub(b), colour.lighter(0.55).bgr(), cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(roi, sub(a), sub(b), dark.bgr(), 1, cv::LINE_AA, kShift);
  }
  seg(at(x - h, s.median), at(x + h, s.median), dark, 3);
  const cv::Point2d m = at(x, s.mean);
  if (std::isfinite(m.y)) {
    draw_marker(roi, m, Marker::diamond, 4, {255, 255, 255}, true);
    draw_marker(roi, m, Marker::diamond, 4, dark, false);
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

void Axes::legend(const std::vector<LegendEntry>& entries, Corner corner) {
  if (entries.empty()) return;
  const TextStyle style{12, palette::kInk.bgr(), false};
  int text_w = 0, line_h = 0;
  for (const auto& e : entries) {
    const cv::Size s = text_size(e.label, style);
    text_w = std::max(text_w, s.width);
    line_h = std::max(line_h, s.height);
  }
  line_h += 3;
  const int sample = 26, pad = 7;
  const int w = pad * 3 + sample + text_w, h = pad * 2 + line_h * static_cast<int>(entries.size());
  int x = plot_.x + plot_.width - w - 8, y = plot_.y + 8;
  switch (corner) {
    case Corner::top_left:
      x = plot_.x + 8;
      break;
    case Corner::bottom_left:
      x = plot_.x + 8;
      y = plot_.y + plot_.height - h - 8;
      break;
    case Corner::bottom_right:
      y = plot_.y + plot_.height - h - 8;
      break;
    case Corner::outside_right:
      x = plot_.x + plot_.width + 10;
      y = plot_.y;
      break;
    case Corner::top_right:
      break;
  }
  cv::Mat& img = figure_.image();
  const cv::Rect box(x, y, w, h);
  cv::Mat region = img(box & cv::Rect(0, 0, img.cols, img.rows));
  region = region * 0.15 + cv::Scalar(255, 255, 255) * 0.85;
  cv::rectangle(img, box, cv::Scalar(190, 190, 190), 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double cy = y + pad + line_h * (i + 0.5);
    const cv::Point2d a(x + pad, cy), b(x + pad + sample, cy);
    if (e.box) {
      cv::rectangle(img, sub(a + cv::Point2d(4, -5)), sub(b + cv::Point2d(-4, 5)),
                    e.style.colour.lighter(0.55).bgr(), cv::FILLED, cv::LINE_AA, kShift);
      cv::rectangle(img, sub(a + cv::Point2d(4, -5)), sub(b + cv::Point2d(-4, 5)),
                    e.style.colour.mixed(palette::kBlack, 0.35).bgr(), 1, cv::LINE_AA, kShift);
    } else {
      if (e.style.width > 0) draw_polyline(img, {a, b}, e.style);
      draw_marker(img, (a + b) * 0.5, e.style.marker, e.style.marker_px, e.style.colour, true);
    }
    draw_text(img, e.label, {x + pad * 2 + sample, static_cast<int>(cy)}, style, Align::start,
              Align::centre);
  }
}

void Axes::colour_bar(Range r, const std::string& label) {
  cv::Mat& img = figure_.image();
  const int x = plot_.x + plot_.width + 14, w = 14, y0 = plot_.y, y1 = plot_.y + plot_.height;
  for (int y = y0; y <= y1; ++y) {
    const double t = static_cast<double>(y1 - y) / (y1 - y0);
    cv::line(img, {x, y}, {x + w, y}, viridis(t).bgr(), 1);
  }
  cv::rectangle(img, {x, y0}, {x + w, y1}, kFrameColour.bgr(), 1);
  for (const Tick& t : linear_ticks(r, 5)) {
    const int y = y1 - static_cast<int>(std::lround((t.value - r.lo) / (r.hi - r.lo) * (y1 - y0)));
    if (y < y0 || y > y1) continue;
    cv::line(img, {x + w, y}, {x + w + 3, y}, kFrameColour.bgr(), 1);
    draw_text(img, t.label, {x + w + 6, y}, kTickStyle, Align::start, Align::centre);
  }
  draw_text(img, label, {x + w + 44, (y0 + y1) / 2}, kLabelStyle, Align::start, Align::centre,
            true);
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
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image_, bytes, {cv::IMWRITE_PNG_COMPRESSION, 6});
  return bytes;
}

}  // namespace uavtrack::plot
