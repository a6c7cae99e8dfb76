// TrackerConfig <-> JSON. The keys are the field names, nested as the structs are; a key that is
// not a field is an error (a typo must not silently leave a default in place).
#include "uavtrack/track/config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

using nlohmann::json;

// Visits the fields of one JSON object: each known key is read with the matching reader; keys
// nobody asked for are collected (over every nested object) and reported together.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path, std::vector<std::string>& unknown)
      : object_(object), path_(std::move(path)), unknown_(unknown) {
    if (!object_.is_object()) throw UsageError("config: '" + where() + "' must be an object");
  }

  void number(const char* key, double& out) {
    if (const json* v = take(key)) {
      if (!v->is_number()) fail(key, "a number");
      out = v->get<double>();
    }
  }
  void integer(const char* key, int& out) {
    if (const json* v = take(key)) {
      if (!v->is_number_integer()) fail(key, "an integer");
      out = v->get<int>();
    }
  }
  void boolean(const char* key, bool& out) {
    if (const json* v = take(key)) {
      if (!v->is_boolean()) fail(key, "true or false");
      out = v->get<bool>();
    }
  }
  void text(const char* key, const std::function<void(const std::string&)>& set) {
    if (const json* v = take(key)) {
      if (!v->is_string()) fail(key, "a string");
      set(v->get<std::string>());
    }
  }
  void section(const char* key, const std::function<void(ObjectReader&)>& read) {
    if (const json* v = take(key)) {
      ObjectReader inner(*v, qualified(key), unknown_);
      read(inner);
      inner.collect_unknown();
    }
  }

  void collect_unknown() const {
    for (const auto& [key, value] : object_.items())
      if (std::find(seen_.begin(), seen_.end(), key) == seen_.end())
        unknown_.push_back(qualified(key));
  }

 private:
  const json* take(const char* key) {
    seen_.emplace_back(key);
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const char* key, const char* expected) const {
    throw UsageError("config: '" + qualified(key) + "' must be " + expected);
  }
  std::string qualified(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  std::string where() const { return path_.empty() ? "(top level)" : path_; }

  const json& object_;
  std::string path_;
  std::vector<std::string>& unknown_;
  std::vector<std::string> seen_;
};

void read_kf(ObjectReader& r, KfParams& kf) {
  r.number("sigma_a", kf.sigma_a);
  r.number("sigma_z", kf.sigma_z);
  r.number("initial_pos_sigma", kf.initial_pos_sigma);
  r.number("initial_vel_sigma", kf.initial_vel_sigma);
}

void read_ekf(ObjectReader& r, EkfParams& ekf) {
  r.number("sigma_a", ekf.sigma_a);
  r.number("sigma_yaw_acc", ekf.sigma_yaw_acc);
  r.number("sigma_vz_acc", ekf.sigma_vz_acc);
  r.number("sigma_z", ekf.sigma_z);
  r.number("initial_pos_sigma", ekf.initial_pos_sigma);
  r.number("initial_speed_sigma", ekf.initial_speed_sigma);
  r.number("initial_yaw_sigma", ekf.initial_yaw_sigma);
  r.number("initial_yaw_rate_sigma", ekf.initial_yaw_rate_sigma);
  r.number("initial_vz_sigma", ekf.initial_vz_sigma);
}

void read_search(ObjectReader& r, SearchParams& s) {
  r.number("octree_resolution_m", s.octree_resolution_m);
  r.number("octomap_resolution_m", s.octomap_resolution_m);
  r.number("voxel_cell_m", s.voxel_cell_m);
  r.number("voxelgrid_leaf_m", s.voxelgrid_leaf_m);
  r.integer("kdtree_leaf_size", s.kdtree_leaf_size);
}

void read_background(ObjectReader& r, BackgroundConfig& b) {
  r.boolean("enabled", b.enabled);
  r.number("voxel_m", b.voxel_m);
  r.number("persist_s", b.persist_s);
  r.number("guard_m", b.guard_m);
  r.boolean("support_plane", b.support_plane);
}

void read_gate(ObjectReader& r, GateConfig& g) {
  r.boolean("adaptive", g.adaptive);
  r.number("k_sigma", g.k_sigma);
  r.number("max_radius_m", g.max_radius_m);
}

void read_measurement(ObjectReader& r, MeasurementConfig& m) {
  r.boolean("mode_seeking", m.mode_seeking);
  r.boolean("point_time", m.point_time);
}

void read_loss(ObjectReader& r, LossConfig& l) {
  r.boolean("enabled", l.enabled);
  r.number("max_unseen_s", l.max_unseen_s);
  r.number("max_sigma_m", l.max_sigma_m);
  r.number("search_speed_mps", l.search_speed_mps);
  r.number("search_all_after_s", l.search_all_after_s);
  r.integer("min_points", l.min_points);
}

void require_positive(double value, const char* name) {
  if (!(value > 0) || !std::isfinite(value))
    throw UsageError(std::string("config: ") + name + " must be positive and finite, got " +
                     std::to_string(value));
}

}  // namespace

FilterKind parse_filter(const std::string& name) {
  if (name == "kf") return FilterKind::kf;
  if (name == "ekf") return FilterKind::ekf;
  if (name == "cv") return FilterKind::cv;
  throw UsageError("unknown filter '" + name + "' (known: kf, ekf, cv)");
}

std::string to_string(FilterKind kind) {
  switch (kind) {
    case FilterKind::kf:
      return "kf";
    case FilterKind::ekf:
      return "ekf";
    case FilterKind::cv:
      return "cv";
  }
  return "?";
}

MissPolicy parse_miss_policy(const std::string& name) {
  if (name == "predict") return MissPolicy::predict;
  if (name == "hold") return MissPolicy::hold;
  throw UsageError("unknown miss policy '" + name + "' (known: predict, hold)");
}

std::string to_string(MissPolicy policy) {
  return policy == MissPolicy::predict ? "predict" : "hold";
}

void validate(const TrackerConfig& c) {
  if (c.integration.scans < 1)
    throw UsageError("config: integration.scans (N) must be at least 1, got " +
                     std::to_string(c.integration.scans));
  require_positive(c.radius_m, "radius_m");
  require_positive(c.kf.sigma_a, "kf.sigma_a");
  require_positive(c.kf.sigma_z, "kf.sigma_z");
  require_positive(c.kf.initial_pos_sigma, "kf.initial_pos_sigma");
  require_positive(c.kf.initial_vel_sigma, "kf.initial_vel_sigma");
  require_positive(c.ekf.sigma_a, "ekf.sigma_a");
  require_positive(c.ekf.sigma_yaw_acc, "ekf.sigma_yaw_acc");
  require_positive(c.ekf.sigma_vz_acc, "ekf.sigma_vz_acc");
  require_positive(c.ekf.sigma_z, "ekf.sigma_z");
  require_positive(c.ekf.initial_pos_sigma, "ekf.initial_pos_sigma");
  require_positive(c.ekf.initial_speed_sigma, "ekf.initial_speed_sigma");
  require_positive(c.ekf.initial_yaw_sigma, "ekf.initial_yaw_sigma");
  require_positive(c.ekf.initial_yaw_rate_sigma, "ekf.initial_yaw_rate_sigma");
  require_positive(c.ekf.initial_vz_sigma, "ekf.initial_vz_sigma");
  require_positive(c.background.voxel_m, "background.voxel_m");
  require_positive(c.background.persist_s, "background.persist_s");
  require_positive(c.background.guard_m, "background.guard_m");
  require_positive(c.gate.k_sigma, "gate.k_sigma");
  require_positive(c.gate.max_radius_m, "gate.max_radius_m");
  require_positive(c.loss.max_unseen_s, "loss.max_unseen_s");
  require_positive(c.loss.max_sigma_m, "loss.max_sigma_m");
  require_positive(c.loss.search_speed_mps, "loss.search_speed_mps");
  require_positive(c.loss.search_all_after_s, "loss.search_all_after_s");
  if (c.loss.min_points < 1)
    throw UsageError("config: loss.min_points must be at least 1, got " +
                     std::to_string(c.loss.min_points));
}

TrackerConfig config_from_json(const nlohmann::json& j, TrackerConfig base) {
  std::vector<std::string> unknown;
  ObjectReader r(j, "", unknown);
  r.text("filter", [&](const std::string& s) { base.filter = parse_filter(s); });
  r.section("integration", [&](ObjectReader& i) {
    i.integer("scans", base.integration.scans);
    i.boolean("sliding", base.integration.sliding);
  });
  r.number("radius_m", base.radius_m);
  r.section("kf", [&](ObjectReader& s) { read_kf(s, base.kf); });
  r.section("ekf", [&](ObjectReader& s) { read_ekf(s, base.ekf); });
  r.text("miss", [&](const std::string& s) { base.miss = parse_miss_policy(s); });
  r.text("backend", [&](const std::string& s) { base.backend = s; });
  r.section("search", [&](ObjectReader& s) { read_search(s, base.search); });
  r.section("background", [&](ObjectReader& s) { read_background(s, base.background); });
  r.section("gate", [&](ObjectReader& s) { read_gate(s, base.gate); });
  r.section("measurement", [&](ObjectReader& s) { read_measurement(s, base.measurement); });
  r.section("loss", [&](ObjectReader& s) { read_loss(s, base.loss); });
  r.collect_unknown();
  if (!unknown.empty()) {
    std::string names;
    for (const std::string& name : unknown) names += (names.empty() ? "" : ", ") + name;
    throw UsageError("config: unknown key(s): " + names);
  }
  validate(base);
  return base;
}

nlohmann::json to_json(const TrackerConfig& c) {
  return json{
      {"filter", to_string(c.filter)},
      {"integration", {{"scans", c.integration.scans}, {"sliding", c.integration.sliding}}},
      {"radius_m", c.radius_m},
      {"kf",
       {{"sigma_a", c.kf.sigma_a},
        {"sigma_z", c.kf.sigma_z},
        {"initial_pos_sigma", c.kf.initial_pos_sigma},
        {"initial_vel_sigma", c.kf.initial_vel_sigma}}},
      {"ekf",
       {{"sigma_a", c.ekf.sigma_a},
        {"sigma_yaw_acc", c.ekf.sigma_yaw_acc},
        {"sigma_vz_acc", c.ekf.sigma_vz_acc},
        {"sigma_z", c.ekf.sigma_z},
        {"initial_pos_sigma", c.ekf.initial_pos_sigma},
        {"initial_speed_sigma", c.ekf.initial_speed_sigma},
        {"initial_yaw_sigma", c.ekf.initial_yaw_sigma},
        {"initial_yaw_rate_sigma", c.ekf.initial_yaw_rate_sigma},
        {"initial_vz_sigma", c.ekf.initial_vz_sigma}}},
      {"miss", to_string(c.miss)},
      {"backend", c.backend},
      {"search",
       {{"octree_resolution_m", c.search.octree_resolution_m},
        {"octomap_resolution_m", c.search.octomap_resolution_m},
        {"voxel_cell_m", c.search.voxel_cell_m},
        {"voxelgrid_leaf_m", c.search.voxelgrid_leaf_m},
        {"kdtree_leaf_size", c.search.kdtree_leaf_size}}},
      {"background",
       {{"enabled", c.background.enabled},
        {"voxel_m", c.background.voxel_m},
        {"persist_s", c.background.persist_s},
        {"guard_m", c.background.guard_m},
        {"support_plane", c.background.support_plane}}},
      {"gate",
       {{"adaptive", c.gate.adaptive},
        {"k_sigma", c.gate.k_sigma},
        {"max_radius_m", c.gate.max_radius_m}}},
      {"measurement",
       {{"mode_seeking", c.measurement.mode_seeking}, {"point_time", c.measurement.point_time}}},
      {"loss",
       {{"enabled", c.loss.enabled},
        {"max_unseen_s", c.loss.max_unseen_s},
        {"max_sigma_m", c.loss.max_sigma_m},
        {"search_speed_mps", c.loss.search_speed_mps},
        {"search_all_after_s", c.loss.search_all_after_s},
        {"min_points", c.loss.min_points}}},
  };
}

}  // namespace uavtrack
