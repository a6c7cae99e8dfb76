#include "uavtrack/sim/flight.hpp"

#include <algorithm>
#include <stdexcept>

#include "json_support.hpp"

namespace uavtrack::sim {

Flight::Flight(std::vector<Knot> knots, std::vector<std::pair<double, double>> no_truth)
    : knots_(std::move(knots)), no_truth_(std::move(no_truth)) {
  if (knots_.empty()) throw std::invalid_argument("flight: no knots");
  for (std::size_t k = 1; k < knots_.size(); ++k)
    if (!(knots_[k].t > knots_[k - 1].t))
      throw std::invalid_argument("flight: knot times must increase strictly");
}

FlightState Flight::state(double t) const {
  FlightState s;
  if (t <= knots_.front().t || knots_.size() == 1) {
    s.position = knots_.front().position;
    return s;
  }
  if (t >= knots_.back().t) {
    s.position = knots_.back().position;
    return s;
  }
  const auto next = std::upper_bound(knots_.begin(), knots_.end(), t,
                                     [](double v, const Knot& k) { return v < k.t; });
  const Knot& k0 = *(next - 1);
  const Knot& k1 = *next;
  const double h = k1.t - k0.t;
  const double u = (t - k0.t) / h;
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
  s.position = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
  s.velocity = (c1 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)))) / h;
  s.acceleration = (2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))) / (h * h);
  return s;
}

bool Flight::has_ground_truth(double t) const {
  return std::none_of(no_truth_.begin(), no_truth_.end(),
                      [t](const auto& gap) { return t > gap.first && t < gap.second; });
}

Flight parse_waypoint_flight(const std::string& text, const std::filesystem::path& source) {
  const detail::JsonReader reader(source);
  const nlohmann::json root = reader.parse(text);
  if (!root.contains("waypoints") || !root.at("waypoints").is_array() ||
      root.at("waypoints").size() < 2)
    reader.fail("waypoints", "expected an array of at least two waypoints");
  const auto& wps = root.at("waypoints");
  std::vector<Knot> knots;
  std::vector<char> given;  // velocity fixed by the file (or a stop)
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const std::string where = "waypoints[" + std::to_string(k) + "]";
    if (!wps[k].is_object()) reader.fail(where, "expected an object");
    Knot knot;
    knot.t = reader.number(wps[k], "t", where);
    knot.position = reader.vec3(wps[k], "p", where);
    if (!knots.empty() && !(knot.t > knots.back().t))
      reader.fail(where + ".t", "times must increase strictly");
    bool fixed = false;
    if (wps[k].contains("v")) {
      knot.velocity = reader.vec3(wps[k], "v", where);
      fixed = true;
    }
    if (wps[k].contains("a")) knot.acceleration = reader.vec3(wps[k], "a", where);
    if (wps[k].contains("stop")) {
      if (!wps[k].at("stop").is_boolean()) reader.fail(where + ".stop", "expected true or false");
      fixed = fixed || wps[k].at("stop").get<bool>();
    }
    knots.push_back(knot);
    given.push_back(fixed);
  }
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    if (given[k]) continue;
    knots[k].velocity =
        (knots[k + 1].position - knots[k - 1].position) / (knots[k + 1].t - knots[k - 1].t);
  }
  return Flight(std::move(knots));
}

Flight load_waypoint_flight(const std::filesystem::path& path) {
  return parse_waypoint_flight(detail::read_text(path), path);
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
