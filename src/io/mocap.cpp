// The TIERS motion-capture CSV (datasets/mocap/README.md) to a Trajectory.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "text_file.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/mocap.hpp"

namespace uavtrack {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

struct Sample {
  std::int64_t ns;  // integer nanoseconds: exact comparisons; seconds only at the end
  Eigen::Vector3d position;
};

/// Splits a CSV line on commas outside double quotes ("""world""" holds no separator).
std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> fields;
  bool quoted = false;
  std::size_t begin = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == ',' && !quoted) {
      fields.push_back(line.substr(begin, i - begin));
      begin = i + 1;
    }
  }
  fields.push_back(line.substr(begin));
  return fields;
}

class CsvParser {
 public:
  explicit CsvParser(const std::filesystem::path& path) : path_(path) {}

  void header(std::string_view line) {
    const auto fields = split_csv(line);
    header_fields_ = fields.size();
    const char* names[5] = {"secs", "nsecs", "x", "y", "z"};
    for (int c = 0; c < 5; ++c) {
      std::optional<std::size_t> found;
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i] == names[c]) found = i;
      if (!found)
        throw InputError(path_, at_line(1),
                         std::string("missing column '") + names[c] +
                             "' (needs secs, nsecs, x, y, z in the header)");
      columns_[c] = *found;
    }
  }

  Sample row(std::string_view line, std::size_t line_no) const {
    const auto fields = split_csv(line);
    if (fields.size() != header_fields_)
      fail(line_no, "expected " + std::to_string(header_fields_) +
                        " fields as in the header, found " + std::to_string(fields.size()));
    const std::int64_t secs = integer(fields[columns_[0]], "secs", line_no);
    const std::int64_t nsecs = integer(fields[columns_[1]], "nsecs", line_no);
    if (nsecs < 0 || nsecs >= kNsPerS)
      fail(line_no, "nsecs " + std::to_string(nsecs) + " not in 0..999999999");
    if (secs < 0 || secs > INT64_MAX / kNsPerS - 1)
      fail(line_no, "secs " + std::to_string(secs) + " out of range");
    return {secs * kNsPerS + nsecs,
            {real(fields[columns_[2]], "x", line_no), real(fields[columns_[3]], "y", line_no),
             real(fields[columns_[4]], "z", line_no)}};
  }

  [[noreturn]] void fail(std::size_t line_no, const std::string& what) const {
    throw InputError(path_, at_line(line_no), what);
  }

 private:
  template <class T>
  T number(std::string_view field, const char* name, std::size_t line_no) const {
    T value{};
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || ec != std::errc() || ptr != field.data() + field.size())
      fail(line_no,
           std::string("column '") + name + "': not a number: '" + std::string(field) + "'");
    return value;
  }
  std::int64_t integer(std::string_view field, const char* name, std::size_t line_no) const {
    return number<std::int64_t>(field, name, line_no);
  }
  double real(std::string_view field, const char* name, std::size_t line_no) const {
    const double value = number<double>(field, name, line_no);
    if (!std::isfinite(value)) fail(line_no, std::string("column '") + name + "' is not finite");
    return value;
  }

  const std::filesystem::path& path_;
  std::size_t header_fields_ = 0;
  std::size_t columns_[5] = {};
};

double seconds_between(const Sample& a, const Sample& b) {
  return static_cast<double>(b.ns - a.ns) * 1e-9;
}

double speed(const Sample& a, const Sample& b) {
  return (b.position - a.position).norm() / seconds_between(a, b);
}

/// Drops rows closer than `near_duplicate_s` to the previous kept row (keeping the first).
std::vector<Sample> drop_near_duplicates(const std::vector<Sample>& rows, double near_duplicate_s,
                                         MocapReport& report) {
  std::vector<Sample> kept;
  kept.reserve(rows.size());
  for (const Sample& s : rows) {
    if (!kept.empty() &&
        (s.ns == kept.back().ns || seconds_between(kept.back(), s) < near_duplicate_s)) {
      ++report.near_duplicates;
      continue;
    }
    kept.push_back(s);
  }
  return kept;
}

/// Removes single samples that jump away and come back: too fast to reach from the previous
/// kept sample and too fast to return from to the next, while the neighbours agree.
std::vector<Sample> drop_glitches(const std::vector<Sample>& samples, double max_speed,
                                  MocapReport& report) {
  std::vector<Sample> kept;
  kept.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!kept.empty() && i + 1 < samples.size()) {
      const Sample& before = kept.back();
      const Sample& next = samples[i + 1];
      if (speed(before, samples[i]) > max_speed && speed(samples[i], next) > max_speed &&
          speed(before, next) <= max_speed) {
        ++report.glitches;
        continue;
      }
    }
    kept.push_back(samples[i]);
  }
  return kept;
}

}  // namespace

std::string MocapReport::summary() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu rows, %zu poses kept; dropped %zu near-duplicate%s and %zu glitch%s; "
                "%zu gap%s (longest %.3f s)",
                rows, kept, near_duplicates, near_duplicates == 1 ? "" : "s", glitches,
                glitches == 1 ? "" : "es", gaps, gaps == 1 ? "" : "s", longest_gap_s);
  return line;
}

Trajectory read_mocap_csv(const std::filesystem::path& path, const MocapOptions& options,
                          MocapReport* report_out) {
  const std::string text = read_text(path);
  CsvParser parser(path);
  std::vector<Sample> rows;
  bool have_header = false;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (!have_header) {
      if (line.empty()) parser.fail(line_no, "empty header line (expected column names)");
      parser.header(line);
      have_header = true;
      return;
    }
    if (line.empty()) return;
    const Sample s = parser.row(line, line_no);
    if (!rows.empty() && s.ns < rows.back().ns)
      parser.fail(line_no, "time goes back by " + std::to_string(seconds_between(s, rows.back())) +
                               " s (secs + nsecs must not decrease)");
    rows.push_back(s);
  });
  if (!have_header) parser.fail(1, "empty file (expected a header line with secs, nsecs, x, y, z)");
  if (rows.empty()) parser.fail(2, "no data rows");

  MocapReport report;
  report.rows = rows.size();
  const std::vector<Sample> samples =
      drop_glitches(drop_near_duplicates(rows, options.near_duplicate_s, report),
                    options.glitch_speed_mps, report);

  Trajectory trajectory;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) {
      const double dt = seconds_between(samples[i - 1], samples[i]);
      if (dt > options.gap_s) {
        ++report.gaps;
        report.longest_gap_s = std::max(report.longest_gap_s, dt);
      }
    }
    // secs + nsecs * 1e-9 in one rounding: ~0.24 us resolution at 1.7e9 s.
    const double stamp = static_cast<double>(samples[i].ns / kNsPerS) +
                         static_cast<double>(samples[i].ns % kNsPerS) * 1e-9;
    trajectory.push_back(stamp, samples[i].position);
  }
  report.kept = trajectory.size();
  if (report_out) *report_out = report;
  return trajectory;
}

}  // namespace uavtrack
