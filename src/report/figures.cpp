#include "figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavtrack/plot/plot.hpp"

namespace uavtrack::report {
namespace {

using plot::Axes;
using plot::box_stats;
using plot::BoxStats;
using plot::category_colour;
using plot::Colour;
using plot::Figure;
using plot::LineStyle;
using plot::Marker;
using plot::padded;
using plot::Range;
using plot::viridis;
namespace palette = plot::palette;

constexpr double kErrorColourMax = 2.0;  // m: the error colour scale saturates here

std::string slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

Colour filter_colour(const std::string& filter) {
  if (filter == "kf") return palette::kBlue;
  if (filter == "ekf") return palette::kVermillion;
  if (filter == "cv") return palette::kGreen;
  return palette::kPurple;
}

std::vector<double> finite(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (std::isfinite(x)) out.push_back(x);
  return out;
}

Range log_range(double lo, double hi) {
  lo = std::max(lo, 1e-4);
  hi = std::max(hi, lo * 10);
  return {std::pow(10.0, std::floor(std::log10(lo) - 0.05)),
          std::pow(10.0, std::ceil(std::log10(hi) + 0.05))};
}

// Over the fixed N only: adaptive integration has no place on an N axis.
Range n_range(const std::vector<int>& scans) {
  std::vector<int> fixed;
  for (int n : scans)
    if (n != engine::kAdaptiveScans) fixed.push_back(n);
  if (fixed.empty()) fixed.push_back(1);
  const auto [lo, hi] = std::minmax_element(fixed.begin(), fixed.end());
  return {*lo / 1.35, *hi * 1.35};
}

std::string mode_title(const std::string& mode) {
  return mode == "sliding" ? "sliding windows (a frame every scan)" : "tumbling windows (paper)";
}

Png finish(Figure& figure, std::string file, std::string title, std::string caption) {
  return {std::move(file), std::move(title), std::move(caption), figure.png()};
}

}  // namespace

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::string run_label(const std::string& filter, int scans) {
  if (scans == engine::kAdaptiveScans) return upper(filter) + " adaptive";
  return upper(filter) + " I" + std::to_string(scans);
}

std::vector<std::size_t> loss_starts(const RunData& run, double distance, double min_s) {
  std::vector<std::size_t> starts;
  std::size_t begin = 0;
  bool above = false;
  for (std::size_t k = 0; k <= run.error.size(); ++k) {
    const bool now = k < run.error.size() && std::isfinite(run.error[k]) && run.error[k] > distance;
    if (now && !above) begin = k;
    if (!now && above && run.estimate.t[k - 1] - run.estimate.t[begin] >= min_s)
      starts.push_back(begin);
    above = now;
  }
  return starts;
}

Png boxplot_figure(const SweepData& data, const std::string& recording, double radius) {
  const std::string backend = data.reference_backend();
  const int rows = static_cast<int>(data.modes.size());
  Figure figure(
      std::max(900, 78 * static_cast<int>(data.filters.size() * data.scans_per_frame.size()) + 330),
      48 + 380 * rows);
  std::string scope = "all recordings pooled";
  for (const RecordingData& rec : data.recordings)
    if (rec.id == recording) scope = rec.name;
  figure.suptitle("Absolute position error per frame — " + scope);
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  std::vector<std::vector<BoxStats>> stats(data.modes.size());
  std::vector<std::string> labels;
  std::vector<Colour> colours;
  for (const TrackerFilter& f : data.filters)
    for (int n : data.scans_per_frame) {
      labels.push_back(run_label(f.label(), n));
      colours.push_back(filter_colour(f.label()));
    }
  for (std::size_t m = 0; m < data.modes.size(); ++m)
    for (const TrackerFilter& f : data.filters)
      for (int n : data.scans_per_frame) {
        std::vector<double> errors;
        for (const RecordingData& rec : data.recordings) {
          if (!recording.empty() && rec.id != recording) continue;
          if (const RunData* r = data.find(rec.id, f, n, data.modes[m], backend, radius))
            for (double e : finite(r->error)) errors.push_back(e);
        }
        stats[m].push_back(box_stats(errors));
        const BoxStats& s = stats[m].back();
        if (s.count == 0) continue;
        double smallest = s.whisker_lo;
        for (double o : s.outliers) smallest = std::min(smallest, o);
        if (smallest > 0) lo = std::min(lo, smallest);
        lo = std::min(lo, s.q1 > 0 ? s.q1 : lo);
        hi = std::max({hi, s.whisker_hi, s.outliers.empty() ? 0.0 : s.outliers.back()});
      }
  const Range y = log_range(std::isfinite(lo) ? lo : 1e-3, hi > 0 ? hi : 1);
  for (int m = 0; m < rows; ++m) {
    Axes ax(figure, figure.cell(rows, 1, m, 0, 40));
    ax.title(mode_title(data.modes[m]) + ", " + backend + ", " + radius_text(radius))
        .y_label("APE [m] (log scale)")
        .x_categories(labels)
        .y_range(y, true)
        .reserve_right(215);
    ax.draw_frame();
    for (std::size_t i = 0; i < stats[m].size(); ++i)
      ax.boxplot(static_cast<double>(i + 1), stats[m][i], colours[i]);
    std::vector<Axes::LegendEntry> legend;
    for (const TrackerFilter& f : data.filters)
      legend.push_back({upper(f.label()), {filter_colour(f.label()), 1.5}, true});
    legend.push_back({"median: bar, mean: diamond", {palette::kGrey, 0, Marker::diamond, 4}});
    legend.push_back({"whiskers: 1.5 IQR (Tukey)", {palette::kGrey, 1.0}});
    ax.legend(legend, Axes::Corner::outside_right);
  }
  std::string name = "pooled";
  for (const RecordingData& rec : data.recordings)
    if (rec.id == recording) name = rec.name;
  const std::string file = "figures/ape_boxplot_" + slug(name) + ".png";
  return finish(figure, file, "APE boxplot — " + scope,
                "Per-frame APE of every filter and integration rate N (I2 = two scans per "
                "frame). Box: quartiles; bar: median; diamond: mean; whiskers: the most extreme "
                "frame within 1.5 IQR; circles: frames beyond. Log scale.");
}

Png trajectory_figure(const SweepData& data, const RunData& run, const RecordingData& rec) {
  Figure figure(1400, 600);
  const std::string filter = run.tracker_filter().label();
  figure.suptitle(rec.name + ": " + run_label(filter, run.scans_per_frame) + ", " + run.mode +
                  ", " + run.backend + " — mean APE " + std::to_string(run.ape.mean).substr(0, 6) +
                  " m, coverage " +
                  std::to_string(static_cast<int>(std::lround(run.quality.coverage * 100))) + " %");
  const auto losses = loss_starts(run, data.quality.distance_m, data.quality.loss_min_s);
  const double t0 = rec.ground_truth.t.empty() ? (run.estimate.t.empty() ? 0 : run.estimate.t[0])
                                               : rec.ground_truth.t.front();
  auto shifted = [t0](std::vector<double> t) {
    for (double& v : t) v -= t0;
    return t;
  };
  const Range colours{0, kErrorColourMax};
  std::vector<double> lx, ly, lz, lt;
  for (std::size_t k : losses) {
    lx.push_back(run.estimate.x[k]);
    ly.push_back(run.estimate.y[k]);
    lz.push_back(run.estimate.z[k]);
    lt.push_back(run.estimate.t[k] - t0);
  }
  const LineStyle gt_style{palette::kGrey.lighter(0.2), 2.0};
  const LineStyle loss_style{palette::kVermillion, 0, Marker::cross, 6};
  {
    Axes ax(figure, cv::Rect(0, 40, 560, 560));
    std::vector<double> xs = rec.ground_truth.x, ys = rec.ground_truth.y;
    xs.insert(xs.end(), run.estimate.x.begin(), run.estimate.x.end());
    ys.insert(ys.end(), run.estimate.y.begin(), run.estimate.y.end());
    const auto [x0, x1] = std::minmax_element(xs.begin(), xs.end());
    const auto [y0, y1] = std::minmax_element(ys.begin(), ys.end());
    ax.title("top view (world frame)").x_label("x [m]").y_label("y [m]");
    if (!xs.empty()) ax.x_range(padded(*x0, *x1)).y_range(padded(*y0, *y1)).equal_aspect();
    ax.draw_frame();
    ax.line(rec.ground_truth.x, rec.ground_truth.y, gt_style);
    ax.scatter(run.estimate.x, run.estimate.y, run.error, colours);
    ax.markers(lx, ly, loss_style);
    ax.legend({{"ground truth", gt_style},
               {"estimate (colour: APE)", {viridis(0.3), 0, Marker::circle, 3}},
               {"loss of track", loss_style}},
              Axes::Corner::bottom_right);
  }
  {
    Axes ax(figure, cv::Rect(560, 40, 840, 560));
    const std::vector<double> gt_t = shifted(rec.ground_truth.t), est_t = shifted(run.estimate.t);
    std::vector<double> zs = rec.ground_truth.z;
    zs.insert(zs.end(), run.estimate.z.begin(), run.estimate.z.end());
    const auto [z0, z1] = std::minmax_element(zs.begin(), zs.end());
    const double t_end = std::max(gt_t.empty() ? 0 : gt_t.back(), est_t.empty() ? 0 : est_t.back());
    ax.title("altitude over time").x_label("time [s]").y_label("z [m]").reserve_right(76);
    ax.x_range({0, std::max(t_end, 1e-3)});
    if (!zs.empty()) ax.y_range(padded(*z0, *z1, 0.1));
    ax.draw_frame();
    ax.line(gt_t, rec.ground_truth.z, gt_style);
    ax.scatter(est_t, run.estimate.z, run.error, colours);
    ax.markers(lt, lz, loss_style);
    ax.colour_bar(colours, "APE [m] (saturates at 2)");
  }
  const std::string file = "figures/trajectories/" + slug(rec.name) + "_" + filter + "_n" +
                           engine::scans_label(run.scans_per_frame) + "_" + run.mode + ".png";
  return finish(figure, file,
                rec.name + " " + run_label(filter, run.scans_per_frame) + " " + run.mode,
                "Ground truth (grey) and estimate coloured by APE; red crosses: starts of a loss "
                "of track (APE above the loss distance for longer than the loss time).");
}

Png error_over_time_figure(const SweepData& data, const RecordingData& rec, double radius) {
  const std::string backend = data.reference_backend();
  const int rows = static_cast<int>(data.modes.size()),
            cols = static_cast<int>(data.filters.size());
  Figure figure(std::max(1200, 470 * cols), 48 + 330 * rows);
  figure.suptitle(rec.name + ": APE over time (" + backend + ")");
  const double t0 = rec.ground_truth.t.empty() ? 0 : rec.ground_truth.t.front();
  double hi = 0, lo = std::numeric_limits<double>::infinity();
  for (const RunData& r : data.runs)
    if (r.recording == rec.id && r.backend == backend && radius_matches(r.radius_m, radius))
      for (double e : finite(r.error)) {
        hi = std::max(hi, e);
        if (e > 0) lo = std::min(lo, e);
      }
  const Range y = log_range(std::isfinite(lo) ? std::max(lo, 1e-3) : 1e-3, hi > 0 ? hi : 1);
  for (int m = 0; m < rows; ++m)
    for (int f = 0; f < cols; ++f) {
      Axes ax(figure, figure.cell(rows, cols, m, f, 40));
      ax.title(upper(data.filters[f].label()) + ", " + data.modes[m])
          .x_label("time [s]")
          .y_label("APE [m]")
          .x_range({0, std::max(rec.duration_s, 1e-3)})
          .y_range(y, true);
      ax.draw_frame();
      ax.hline(data.quality.distance_m, palette::kGrey, 1.0, true);
      std::vector<Axes::LegendEntry> legend;
      for (std::size_t k = 0; k < data.scans_per_frame.size(); ++k) {
        const RunData* r = data.find(rec.id, data.filters[f], data.scans_per_frame[k],
                                     data.modes[m], backend, radius);
        if (!r) continue;
        std::vector<double> t = r->estimate.t;
        for (double& v : t) v -= t0;
        const LineStyle style{category_colour(k), 1.2};
        ax.line(t, r->error, style);
        legend.push_back({"N = " + engine::scans_label(data.scans_per_frame[k]), style});
      }
      legend.push_back({"loss distance", {palette::kGrey, 1.0, Marker::none, 0, true}});
      if (f == 0 && m == 0) ax.legend(legend, Axes::Corner::bottom_right);
    }
  return finish(figure, "figures/error_over_time_" + slug(rec.name) + ".png",
                rec.name + ": APE over time",
                "Per-frame APE of every N for each filter and mode (log scale); the dashed line is "
                "the loss distance.");
}

std::optional<Png> latency_figure(const SweepData& data, const std::string& recording) {
  if (data.timings.empty()) return std::nullopt;
  const int rows = static_cast<int>(data.modes.size());
  Figure figure(1500, 48 + 340 * rows);
  figure.suptitle("Per-frame latency against N (timing pass, one thread)");
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const TimingData& t : data.timings)
    if (t.recording == recording) {
      lo = std::min(lo, t.latency.total.p50 * 1e3);
      hi = std::max(hi, t.latency.total.p99 * 1e3);
    }
  if (!(hi > 0)) return std::nullopt;
  const Range y = log_range(std::max(lo, 1e-4), hi);
  const char* names[] = {"p50", "p95", "p99"};
  for (int m = 0; m < rows; ++m)
    for (int p = 0; p < 3; ++p) {
      Axes ax(figure, figure.cell(rows, 3, m, p, 40));
      if (p == 2) ax.reserve_right(130);
      ax.title(std::string(names[p]) + ", " + data.modes[m])
          .x_label("scans integrated N (log)")
          .y_label("latency per frame [ms]")
          .x_range(n_range(data.scans_per_frame), true)
          .y_range(y, true);
      ax.draw_frame();
      std::vector<Axes::LegendEntry> legend;
      for (std::size_t b = 0; b < data.backends.size(); ++b) {
        std::vector<double> xs, ys;
        for (int n : data.scans_per_frame)
          if (const TimingData* t = data.timing(recording, n, data.modes[m], data.backends[b]);
              t && n != engine::kAdaptiveScans) {
            const Percentiles& l = t->latency.total;
            xs.push_back(n);
            ys.push_back((p == 0 ? l.p50 : p == 1 ? l.p95 : l.p99) * 1e3);
          }
        const LineStyle style{category_colour(b), 1.8, Marker::circle, 3.5};
        ax.line(xs, ys, style);
        legend.push_back({data.backends[b], style});
      }
      if (p == 2) ax.legend(legend, Axes::Corner::outside_right);
    }
  return finish(figure, "figures/latency_" + slug(recording) + ".png", "Backend latency",
                "Total per-frame latency (window update and build, radius search, filter) of "
                "each backend, percentiles over the timed frames; log-log.");
}

std::optional<Png> backend_accuracy_figure(const SweepData& data, const std::string& recording,
                                           double radius,
                                           const std::vector<std::string>& approximate) {
  if (approximate.empty()) return std::nullopt;
  const std::string ref = data.reference_backend();
  const int rows = static_cast<int>(data.modes.size()),
            cols = static_cast<int>(data.filters.size());
  Figure figure(std::max(1200, 470 * cols + 130), 48 + 320 * rows);
  figure.suptitle("Approximate backends: mean APE minus " + ref + "'s");
  double lo = 0, hi = 0;
  for (const std::string& b : approximate)
    for (const RunData& r : data.runs)
      if (r.recording == recording && r.backend == b && radius_matches(r.radius_m, radius))
        if (const RunData* base =
                data.find(recording, r.tracker_filter(), r.scans_per_frame, r.mode, ref, radius)) {
          lo = std::min(lo, r.ape.mean - base->ape.mean);
          hi = std::max(hi, r.ape.mean - base->ape.mean);
        }
  const Range y = padded(lo, hi, 0.1);
  for (int m = 0; m < rows; ++m)
    for (int f = 0; f < cols; ++f) {
      Axes ax(figure, figure.cell(rows, cols, m, f, 40));
      if (f == cols - 1) ax.reserve_right(130);
      ax.title(upper(data.filters[f].label()) + ", " + data.modes[m])
          .x_label("scans integrated N (log)")
          .y_label("Δ mean APE [m]")
          .x_range(n_range(data.scans_per_frame), true)
          .y_range(y);
      ax.draw_frame();
      ax.hline(0, palette::kGrey, 1.0, true);
      std::vector<Axes::LegendEntry> legend;
      for (std::size_t b = 0; b < approximate.size(); ++b) {
        std::vector<double> xs, ys;
        for (int n : data.scans_per_frame) {
          const RunData* r =
              data.find(recording, data.filters[f], n, data.modes[m], approximate[b], radius);
          const RunData* base =
              data.find(recording, data.filters[f], n, data.modes[m], ref, radius);
          if (r && base && n != engine::kAdaptiveScans) {
            xs.push_back(n);
            ys.push_back(r->ape.mean - base->ape.mean);
          }
        }
        const auto it = std::find(data.backends.begin(), data.backends.end(), approximate[b]);
        const LineStyle style{category_colour(static_cast<std::size_t>(it - data.backends.begin())),
                              1.8, Marker::square, 3.5};
        ax.line(xs, ys, style);
        legend.push_back({approximate[b], style});
      }
      if (f == cols - 1) ax.legend(legend, Axes::Corner::outside_right);
    }
  return finish(figure, "figures/backend_accuracy_" + slug(recording) + ".png",
                "Approximate backends' accuracy",
                "Mean APE of each approximate backend minus the exact reference's, per filter, N "
                "and mode (0: no loss of accuracy).");
}

}  // namespace uavtrack::report
