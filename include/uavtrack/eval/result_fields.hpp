#pragma once
// A run's results (ApeFigures, TrackQuality, ObservableCoverage, LatencyStats) list their fields
// once, beside each struct, as the inputs do (io/json_reader.hpp): that list writes summary.json,
// `eval --json`, the sweep's run and timing files, reads the run files back for the report, and
// names the columns of results.csv and results.json. A new metric is its field, its computation
// and one line in the list:
//
//   v("mean", a.mean, results::column("ape_mean_m"));
//
// The tags below say where a field goes besides the JSON forms. json_io's reader and validator
// ignore them, so one list serves both.
#include <nlohmann/json.hpp>
#include <type_traits>

#include "uavtrack/io/json_reader.hpp"

namespace uavtrack::results {

/// The field's column in results.csv and results.json (a row per run); a field without one is
/// in the JSON forms only.
struct Column {
  const char* name;
  /// results.csv's later columns come after the run's identity columns, so that the columns
  /// readers already index by position keep their places.
  bool late = false;
};
constexpr Column column(const char* name) {
  return {name};
}
constexpr Column late_column(const char* name) {
  return {name, true};
}

/// Not in the sweep's run files (summary.json and `eval --json` only): the run files never had
/// it, and adding it would change the bytes of every run file.
struct NotInRunFiles {};
inline constexpr NotInRunFiles not_in_run_files;

/// Counted from the tracker's frames: an estimate judged without them (`eval` of a TUM file)
/// leaves the field out.
struct OfFrames {};
inline constexpr OfFrames of_frames;

template <class Tag, class... Rules>
inline constexpr bool tagged = (std::is_same_v<Tag, Rules> || ...);

/// Which JSON form a results writer makes.
enum class Form {
  summary,     // summary.json of `run`
  run_file,    // runs/<hash>.json of a sweep
  trajectory,  // `eval --json`: an estimate without the tracker's frames
};

/// Writes a result struct's fields as a JSON object in one form.
class Writer {
 public:
  explicit Writer(Form form) : form_(form) {}

  template <class T, class... Rules>
  void operator()(const char* key, const T& value, const Rules&...) {
    if (form_ == Form::run_file && tagged<NotInRunFiles, Rules...>) return;
    if (form_ == Form::trajectory && tagged<OfFrames, Rules...>) return;
    if constexpr (json_io::detail::HasFields<const T>) {
      out_[key] = write(value, form_);
    } else {
      out_[key] = json_io::Writer::to_value(value);
    }
  }

  template <class S>
  static nlohmann::json write(const S& s, Form form) {
    Writer writer(form);
    fields(writer, s);
    return std::move(writer.out_);
  }

 private:
  Form form_;
  nlohmann::json out_ = nlohmann::json::object();
};

template <class S>
nlohmann::json write(const S& s, Form form) {
  return Writer::write(s, form);
}

}  // namespace uavtrack::results
