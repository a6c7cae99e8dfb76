#include "uavtrack/sim/flight.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "json_support.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack::sim {

namespace {

// The speed on u in [0, 1] is at most the largest norm of the velocity's Bernstein control
// points (a Bezier curve stays in their convex hull): 5 (b[i+1] - b[i]) / h, b the quintic's
// own control points, b[i] = sum over j <= i of C(i, j) / C(5, j) c[j]. 1e-9 for rounding.
double speed_bound(const std::array<Eigen::Vector3d, 6>& c, double h) {
  constexpr double kBinomial[6][6] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1},
                                      {1, 5, 10, 10, 5, 1}};
  std::array<Eigen::Vector3d, 6> b;
  for (int i = 0; i < 6; ++i) {
    b[i].setZero();
    for (int j = 0; j <= i; ++j) b[i] += kBinomial[i][j] / kBinomial[5][j] * c[j];
  }
  double fastest = 0.0;
  for (int i = 0; i < 5; ++i) fastest = std::max(fastest, 5.0 * (b[i + 1] - b[i]).norm() / h);
  return fastest * (1.0 + 1e-9);
}

}  // namespace

Flight::Flight(std::vector<Knot> knots, std::vector<std::pair<double, double>> no_truth)
    : knots_(std::move(knots)), no_truth_(std::move(no_truth)) {
  if (knots_.empty()) throw std::invalid_argument("flight: no knots");
  for (std::size_t k = 1; k < knots_.size(); ++k)
    if (!(knots_[k].t > knots_[k - 1].t))
      throw std::invalid_argument("flight: knot times must increase strictly");
  for (std::size_t k = 0; k + 1 < knots_.size(); ++k) {
    const Knot& k0 = knots_[k];
    const Knot& k1 = knots_[k + 1];
    const double h = k1.t - k0.t;
    // Power-basis coefficients of the quintic in u matching p, v, a at both ends.
    const Eigen::Vector3d c0 = k0.position;
    const Eigen::Vector3d c1 = h * k0.velocity;
    const Eigen::Vector3d c2 = 0.5 * h * h * k0.acceleration;
    const Eigen::Vector3d P = k1.position - (c0 + c1 + c2);
    const Eigen::Vector3d V = h * k1.velocity - (c1 + 2.0 * c2);
    const Eigen::Vector3d A = h * h * k1.acceleration - 2.0 * c2;
    const Eigen::Vector3d c3 = 10.0 * P - 4.0 * V + 0.5 * A;
    const Eigen::Vector3d c4 = -15.0 * P + 7.0 * V - A;
    const Eigen::Vector3d c5 = 6.0 * P - 3.0 * V + 0.5 * A;
    segments_.push_back({k0.t, h, {c0, c1, c2, c3, c4, c5}});
    max_speed_ = std::max(max_speed_, speed_bound(segments_.back().c, h));
  }
}

const Flight::Segment* Flight::segment_at(double t, const Eigen::Vector3d** hover) const {
  if (t <= knots_.front().t || knots_.size() == 1) {
    *hover = &knots_.front().position;
    return nullptr;
  }
  if (t >= knots_.back().t) {
    *hover = &knots_.back().position;
    return nullptr;
  }
  const auto next = std::upper_bound(knots_.begin(), knots_.end(), t,
                                     [](double v, const Knot& k) { return v < k.t; });
  return &segments_[static_cast<std::size_t>(next - knots_.begin()) - 1];
}

FlightState Flight::state(double t) const {
  FlightState s;
  const Eigen::Vector3d* hover = nullptr;
  const Segment* seg = segment_at(t, &hover);
  if (!seg) {
    s.position = *hover;
    return s;
  }
  const double h = seg->h;
  const double u = (t - seg->t0) / h;
  const auto& [c0, c1, c2, c3, c4, c5] = seg->c;
  s.position = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
  s.velocity = (c1 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)))) / h;
  s.acceleration = (2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))) / (h * h);
  return s;
}

Eigen::Vector3d Flight::position(double t) const {
  const Eigen::Vector3d* hover = nullptr;
  const Segment* seg = segment_at(t, &hover);
  if (!seg) return *hover;
  const double u = (t - seg->t0) / seg->h;
  const auto& [c0, c1, c2, c3, c4, c5] = seg->c;
  return c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
}

bool Flight::has_ground_truth(double t) const {
  return std::none_of(no_truth_.begin(), no_truth_.end(),
                      [t](const auto& gap) { return t > gap.first && t < gap.second; });
}

namespace {

struct WaypointFile {
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> v;  // absent: from the neighbours (central difference)
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  bool stop = false;  // the velocity is the given one (zero when absent)
};

template <class V, json_io::Either<WaypointFile> S>
void fields(V& v, S& w) {
  v("t", w.t, json_io::required, detail::kDayS);
  v("p", w.p, json_io::required, detail::kPlaceM);
  v("v", w.v, json_io::within(-1000, 1000));  // m/s: ten times a racing drone's
  v("a", w.a, json_io::within(-1000, 1000));  // m/s^2
  v("stop", w.stop);
}

struct FlightFile {
  std::string name;
  std::string description;
  std::string frame;  // in words, for whoever reads the file
  std::vector<WaypointFile> waypoints;
};

template <class V, json_io::Either<FlightFile> S>
void fields(V& v, S& f) {
  v("name", f.name);
  v("description", f.description);
  v("frame", f.frame);
  v("waypoints", f.waypoints, json_io::required);
}

}  // namespace

Flight parse_waypoint_flight(const std::string& text, const std::filesystem::path& source) {
  const auto file = detail::read_as<FlightFile>(text, source);
  if (file.waypoints.size() < 2)
    throw InputError(source, "waypoints", "expected an array of at least two waypoints");
  std::vector<Knot> knots;
  std::vector<char> given;  // velocity fixed by the file (or a stop)
  for (std::size_t k = 0; k < file.waypoints.size(); ++k) {
    const WaypointFile& w = file.waypoints[k];
    if (!knots.empty() && !(w.t > knots.back().t))
      throw InputError(source, "waypoints[" + std::to_string(k) + "].t",
                       "times must increase strictly");
    Knot knot;
    knot.t = w.t;
    knot.position = w.p;
    knot.velocity = w.v.value_or(Eigen::Vector3d::Zero());
    knot.acceleration = w.a;
    knots.push_back(knot);
    given.push_back(w.v || w.stop);
  }
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    if (given[k]) continue;
    knots[k].velocity =
        (knots[k + 1].position - knots[k - 1].position) / (knots[k + 1].t - knots[k - 1].t);
  }
  return Flight(std::move(knots));
}

Flight load_waypoint_flight(const std::filesystem::path& path) {
  return parse_waypoint_flight(read_text(path), path);
}

Flight flight_from_samples(const Trajectory& samples, const Placement& placement,
                           const GapPolicy& gaps) {
  std::vector<Knot> knots;
  std::size_t first = 0;
  while (first < samples.size() &&
         samples.stamps[first] < samples.stamps.front() + placement.skip_s)
    ++first;
  if (samples.size() - first < 2)
    throw std::invalid_argument("flight: fewer than two samples after the skipped start");
  const double t0 = samples.stamps[first];
  for (std::size_t i = first; i < samples.size(); ++i) {
    Knot k;
    k.t = samples.stamps[i] - t0;
    k.position = placement.transform * samples.positions[i];
    knots.push_back(k);
  }
  // Intervals without ground truth, and the runs of samples between them (derivatives are
  // estimated within a run only).
  std::vector<std::pair<double, double>> no_truth;
  std::vector<std::size_t> run_start(knots.size(), 0), run_end(knots.size(), 0);
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= knots.size(); ++i) {
    const bool split = i == knots.size() || knots[i].t - knots[i - 1].t > gaps.bridge_s;
    if (!split) continue;
    if (i < knots.size()) no_truth.emplace_back(knots[i - 1].t, knots[i].t);
    for (std::size_t j = begin; j < i; ++j) run_start[j] = begin, run_end[j] = i - 1;
    begin = i;
  }
  auto central = [&](std::size_t i, auto value) -> Eigen::Vector3d {
    std::size_t lo = i, hi = i;
    while (lo > run_start[i] && knots[i].t - knots[lo - 1].t <= gaps.derivative_window_s) --lo;
    while (hi < run_end[i] && knots[hi + 1].t - knots[i].t <= gaps.derivative_window_s) ++hi;
    if (hi == lo) return Eigen::Vector3d::Zero();
    return (value(hi) - value(lo)) / (knots[hi].t - knots[lo].t);
  };
  std::vector<Eigen::Vector3d> v(knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i)
    v[i] = central(i, [&](std::size_t j) { return knots[j].position; });
  for (std::size_t i = 0; i < knots.size(); ++i) {
    knots[i].velocity = v[i];
    knots[i].acceleration = central(i, [&](std::size_t j) { return v[j]; });
  }
  return Flight(std::move(knots), std::move(no_truth));
}

}  // namespace uavtrack::sim
