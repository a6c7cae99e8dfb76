// reports/perf/latest.png: one small trend panel per benchmark and per replay, oldest run left.
#include "uavtrack/perf/trend.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/perf/compare.hpp"
#include "uavtrack/plot/plot.hpp"

namespace uavtrack::perf {
namespace {

using plot::Axes;
using plot::LineStyle;
using plot::Marker;
namespace palette = plot::palette;

const LineStyle kMedian{palette::kBlue, 1.8, Marker::circle, 3};
const LineStyle kSpread{palette::kSky, 1.0};
const LineStyle kNormalised{palette::kOrange, 1.8, Marker::none, 3, true};
const LineStyle kInstructions{palette::kGreen, 1.8, Marker::circle, 3};
const LineStyle kFlag{palette::kVermillion, 2, Marker::cross, 6};

struct Series {
  std::vector<double> x, y;
  LineStyle style;
};

struct Panel {
  std::string title, unit;
  std::vector<Series> series;
  std::vector<std::array<double, 3>> spread;  // x, low, high: the MAD bars
  Series flagged{{}, {}, kFlag};
};

/// The unit that puts `ns` between 1 and 1000.
std::pair<double, std::string> time_unit(double ns) {
  if (ns >= 1e9) return {1e-9, "s"};
  if (ns >= 1e6) return {1e-6, "ms"};
  if (ns >= 1e3) return {1e-3, "µs"};
  return {1, "ns"};
}

void draw_panel(plot::Figure& figure, const cv::Rect& cell, const Panel& panel,
                const std::vector<std::string>& run_labels) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : panel.series)
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  for (const auto& bar : panel.spread) lo = std::min(lo, bar[1]), hi = std::max(hi, bar[2]);
  if (!std::isfinite(lo)) return;
  Axes axes(figure, cell);
  axes.title(panel.title)
      .y_label(panel.unit)
      .x_label("run (history record)")
      .x_categories(run_labels)
      .y_range(plot::padded(lo, hi, 0.08));
  axes.draw_frame();
  for (const auto& bar : panel.spread) axes.line({bar[0], bar[0]}, {bar[1], bar[2]}, kSpread);
  for (const Series& s : panel.series) axes.line(s.x, s.y, s.style);
  axes.markers(panel.flagged.x, panel.flagged.y, panel.flagged.style);
}

void draw_legend(plot::Figure& figure, int y) {
  const plot::TextStyle style{13, palette::kInk.bgr(), false};
  cv::Mat& img = figure.image();
  int x = 20;
  const auto item = [&](const LineStyle& s, const std::string& text) {
    if (s.marker == Marker::cross) {
      cv::line(img, {x + 6, y - 6}, {x + 18, y + 6}, s.colour.bgr(), 2, cv::LINE_AA);
      cv::line(img, {x + 6, y + 6}, {x + 18, y - 6}, s.colour.bgr(), 2, cv::LINE_AA);
    } else {
      for (int k = 0; k < 24; k += s.dashed ? 8 : 24)
        cv::line(img, {x + k, y}, {x + k + (s.dashed ? 5 : 24), y}, s.colour.bgr(), 2, cv::LINE_AA);
    }
    plot::draw_text(img, text, {x + 30, y}, style, plot::Align::start, plot::Align::centre);
    x += 30 + plot::text_size(text, style).width + 28;
  };
  item(kMedian, "median time (bars: ± MAD)");
  item(kNormalised, "median ÷ reference kernel × newest reference");
  item(kInstructions, "callgrind instructions");
  item(kFlag, "flagged against the previous run");
}

}  // namespace

void write_trend_png(const std::filesystem::path& path, const std::vector<Record>& history,
                     const TrendOptions& options) {
  const std::size_t first = history.size() > options.last ? history.size() - options.last : 0;
  const std::size_t runs = history.size() - first;

  // Which points are flagged: each run against its predecessor, as `perf compare` would.
  std::vector<std::set<std::string>> flagged(runs);
  for (std::size_t k = std::max<std::size_t>(first, 1); k < history.size(); ++k)
    for (const Delta& d : compare(history[k - 1], history[k]).deltas)
      if (d.regression()) flagged[k - first].insert(d.name);

  // Category axis: x = 1..runs; about eight labelled ticks.
  std::vector<std::string> run_labels(runs);
  const std::size_t step = std::max<std::size_t>(1, (runs + 7) / 8);
  for (std::size_t k = 0; k < runs; ++k)
    if (k % step == 0 || k + 1 == runs) (run_labels[k] = "#") += std::to_string(first + k);

  std::set<std::string> time_names, instruction_names;
  for (std::size_t k = first; k < history.size(); ++k) {
    for (const auto& entry : history[k].times) time_names.insert(entry.first);
    for (const auto& entry : history[k].instructions) instruction_names.insert(entry.first);
  }
  const Record newest = history.empty() ? Record{} : history.back();
  const auto newest_ref = newest.times.find(newest.reference);

  std::vector<Panel> panels;
  for (const std::string& name : time_names) {
    double typical = 0;
    for (std::size_t k = first; k < history.size(); ++k)
      if (auto it = history[k].times.find(name); it != history[k].times.end())
        typical = std::max(typical, it->second.median_ns);
    const auto [scale, unit] = time_unit(typical);
    Panel panel{name, "time (" + unit + ")", {}, {}};
    Series raw{{}, {}, kMedian}, normalised{{}, {}, kNormalised};
    for (std::size_t k = first; k < history.size(); ++k) {
      const Record& r = history[k];
      const auto it = r.times.find(name);
      if (it == r.times.end()) continue;
      const TimeStat& s = it->second;
      const double x = static_cast<double>(k - first + 1);
      raw.x.push_back(x);
      raw.y.push_back(s.median_ns * scale);
      panel.spread.push_back(
          {x, (s.median_ns - s.mad_ns) * scale, (s.median_ns + s.mad_ns) * scale});
      if (flagged[k - first].count(name)) {
        panel.flagged.x.push_back(x);
        panel.flagged.y.push_back(s.median_ns * scale);
      }
      const auto ref = r.times.find(r.reference);
      if (name != newest.reference && newest_ref != newest.times.end() && ref != r.times.end() &&
          r.reference == newest.reference && ref->second.median_ns > 0) {
        normalised.x.push_back(x);
        normalised.y.push_back(s.median_ns / ref->second.median_ns * newest_ref->second.median_ns *
                               scale);
      }
    }
    panel.series.push_back(std::move(raw));
    if (!normalised.x.empty()) panel.series.push_back(std::move(normalised));
    panels.push_back(std::move(panel));
  }
  for (const std::string& name : instruction_names) {
    Panel panel{name, "instructions (millions)", {}, {}};
    Series counts{{}, {}, kInstructions};
    for (std::size_t k = first; k < history.size(); ++k)
      if (auto it = history[k].instructions.find(name); it != history[k].instructions.end()) {
        const double x = static_cast<double>(k - first + 1);
        const double v = static_cast<double>(it->second) * 1e-6;
        counts.x.push_back(x);
        counts.y.push_back(v);
        if (flagged[k - first].count(name)) {
          panel.flagged.x.push_back(x);
          panel.flagged.y.push_back(v);
        }
      }
    panel.series.push_back(std::move(counts));
    panels.push_back(std::move(panel));
  }

  const int columns = std::max(1, options.columns);
  const int rows = std::max(1, (static_cast<int>(panels.size()) + columns - 1) / columns);
  const int header = 72;
  plot::Figure figure(columns * options.panel_width, header + rows * options.panel_height);
  std::ostringstream heading;
  heading << "uavtrack performance history: " << runs << " run(s)";
  if (!history.empty())
    heading << "; newest #" << history.size() - 1 << " " << newest.commit.substr(0, 10)
            << (newest.dirty ? "+dirty" : "") << ", " << newest.date;
  figure.suptitle(heading.str());
  draw_legend(figure, 52);
  for (std::size_t k = 0; k < panels.size(); ++k)
    draw_panel(figure,
               figure.cell(rows, columns, static_cast<int>(k) / columns,
                           static_cast<int>(k) % columns, header),
               panels[k], run_labels);
  const std::vector<unsigned char> png = figure.png();
  if (png.empty()) throw std::runtime_error("PNG encoding failed for " + path.string());
  write_text_atomically(path,
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace uavtrack::perf
