// The claims of Catalano et al. (2023), checked on this sweep's runs (see claims.hpp):
//   1. KF with 2 scans has the lowest error (mean APE, among every filter and N of the profile);
//   2. EKF is worse than KF (a higher mean APE at every N);
//   3. only CV keeps the target all along (CV at every N, KF and EKF not at every N).
#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace uavtrack::report {
namespace {

std::string num(double v, int decimals) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << v;
  return out.str();
}

std::vector<std::string> profiles(const SweepData& data) {
  std::vector<std::string> out;
  for (const TrackerFilter& f : data.filters)
    if (std::find(out.begin(), out.end(), f.tracker) == out.end()) out.push_back(f.tracker);
  return out;
}

struct Scope {
  const SweepData& data;
  std::string recording, profile, mode, backend;
  double radius = 0;

  const RunData* run(const std::string& filter, int n) const {
    return data.find(recording, {profile, filter}, n, mode, backend, radius);
  }
  /// Coverage while observable, or the plain coverage for run files from before it existed.
  static double kept(const RunData& r) {
    return std::isfinite(r.quality.observable.coverage) ? r.quality.observable.coverage
                                                        : r.quality.coverage;
  }
};

using Row = std::vector<std::string>;

Row lowest_error(const Scope& s) {
  const RunData* kf2 = s.run("kf", 2);
  if (!kf2) return {"KF with 2 scans has the lowest error", "not run", "KF N = 2 not swept"};
  std::string best_label = "KF N = 2";
  double best = kf2->ape.mean;
  for (const char* f : {"kf", "ekf", "cv"})
    for (int n : s.data.scans_per_frame)
      if (const RunData* r = s.run(f, n); r && r != kf2 && r->ape.mean < best) {
        best = r->ape.mean;
        best_label = f + std::string(" N = ") + std::to_string(n);
      }
  const bool holds = best_label == "KF N = 2";
  return {"KF with 2 scans has the lowest error", holds ? "yes" : "no",
          "KF N = 2: " + num(kf2->ape.mean, 4) + " m" +
              (holds ? "" : "; lowest: " + best_label + " " + num(best, 4) + " m")};
}

Row ekf_worse(const Scope& s) {
  int compared = 0, worse = 0;
  std::string figures;
  for (int n : s.data.scans_per_frame) {
    const RunData* kf = s.run("kf", n);
    const RunData* ekf = s.run("ekf", n);
    if (!kf || !ekf) continue;
    ++compared;
    if (ekf->ape.mean > kf->ape.mean) ++worse;
    figures += (figures.empty() ? "" : "; ") + std::string("N = ") + std::to_string(n) + " " +
               num(ekf->ape.mean, 3) + " vs " + num(kf->ape.mean, 3);
  }
  if (compared == 0) return {"EKF is worse than KF", "not run", "KF and EKF not both swept"};
  return {"EKF is worse than KF", worse == compared ? "yes" : "no",
          "EKF worse at " + std::to_string(worse) + " of " + std::to_string(compared) +
              " N (EKF vs KF mean APE, m: " + figures + ")"};
}

/// The lowest coverage while observable over N, and whether every N was run.
std::pair<double, bool> worst_coverage(const Scope& s, const std::string& filter) {
  double worst = std::numeric_limits<double>::infinity();
  bool any = false;
  for (int n : s.data.scans_per_frame)
    if (const RunData* r = s.run(filter, n)) {
      worst = std::min(worst, Scope::kept(*r));
      any = true;
    }
  return {worst, any};
}

Row only_cv_keeps(const Scope& s) {
  const auto [cv, cv_run] = worst_coverage(s, "cv");
  const auto [kf, kf_run] = worst_coverage(s, "kf");
  const auto [ekf, ekf_run] = worst_coverage(s, "ekf");
  if (!cv_run || !kf_run || !ekf_run)
    return {"only CV keeps the target all along", "not run", "CV, KF and EKF not all swept"};
  const bool holds = cv >= kKeepsTarget && kf < kKeepsTarget && ekf < kKeepsTarget;
  return {"only CV keeps the target all along", holds ? "yes" : "no",
          "lowest coverage in view over N: CV " + num(cv, 3) + ", KF " + num(kf, 3) + ", EKF " +
              num(ekf, 3)};
}

}  // namespace

void claims_table(Document& doc, const SweepData& data) {
  const std::string backend = data.reference_backend();
  const double radius = data.radii.empty() ? kOwnRadius : data.radii.front();
  std::vector<Row> rows;
  for (const RecordingData& rec : data.recordings)
    for (const std::string& profile : profiles(data))
      for (const std::string& mode : data.modes) {
        const Scope s{data, rec.id, profile, mode, backend, radius};
        for (Row row : {lowest_error(s), ekf_worse(s), only_cv_keeps(s)}) {
          row.insert(row.begin(), {rec.name, profile.empty() ? "—" : profile, mode});
          rows.push_back(std::move(row));
        }
      }
  doc.table({"recording", "tracker", "mode", "claim", "reproduces", "figures"}, rows);
  doc.paragraph("Backend " + backend + ", " + radius_text(radius) +
                ". \"Keeps the target\": coverage while the UAV is in the field of view at "
                "least " +
                num(kKeepsTarget, 2) +
                " at every N swept. The paper's figures come from the authors' recording: a "
                "claim that does not reproduce here says what this recording does, not that the "
                "paper is wrong.");
}

}  // namespace uavtrack::report
