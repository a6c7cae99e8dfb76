#pragma once
// The result folder of a sweep:
//   sweep.json               the manifest: spec, recordings, every planned run (deterministic)
//   recordings/<id>.json     each recording's summary and ground truth (deterministic)
//   runs/<hash>.json         one finished combination (deterministic)
//   timing/<group>.json      latency of one (recording, N, mode, backend) from the timing pass
//   timing/sweep-info.json   machine, commit, date, threads, wall times of the last session
//   timing/finished-runs.txt the run files seen whole, by file state (finished_runs.hpp)
// Files under runs/ and recordings/ and sweep.json are byte-identical whatever the thread
// count, the order the tasks ran in, sharding or resuming by one build (the code id is part of
// every run and group hash, see code_id.hpp); timing/ holds measurements and is excluded from
// that guarantee. Every file is written atomically.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace uavtrack::engine {

class FinishedRuns;  // finished_runs.hpp

class ResultStore {
 public:
  explicit ResultStore(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path manifest_path() const { return dir_ / "sweep.json"; }
  std::filesystem::path run_path(const std::string& hash) const;
  std::filesystem::path timing_path(const std::string& group_hash) const;
  std::filesystem::path recording_path(const std::string& id) const;
  std::filesystem::path info_path() const { return dir_ / "timing" / "sweep-info.json"; }

  /// A run counts as finished when its file parses and names the same hash (anything else,
  /// e.g. a file truncated by a full disk, is redone). The hash holds the code id, so results
  /// of other code are never found here. A file written by write_run or found whole before is
  /// not parsed again while unchanged (inode, size, times: DIR/timing/finished-runs.txt).
  bool has_run(const std::string& hash) const;
  /// runs/<hash>.json written atomically by `write`, and noted as whole.
  void write_run(const std::string& hash, const std::function<void(std::ostream&)>& write) const;
  void write_run(const std::string& hash, const nlohmann::json& run) const;
  /// The index of whole run files saved (at the end of a sweep; a killed one loses only that).
  void save_finished_runs() const;
  /// A group's timing counts as done when its file names the group and was measured under the
  /// same `conditions` (timing_conditions: the timing options and the machine).
  bool has_timing(const std::string& group_hash, const nlohmann::json& conditions) const;

  /// Pretty (one-space indent) or compact, newline-terminated.
  static void write_json(const std::filesystem::path& path, const nlohmann::json& j,
                         bool pretty = true);
  /// The JSON `write` streams (a record too long to hold as a tree), newline-terminated.
  static void write_streamed(const std::filesystem::path& path,
                             const std::function<void(std::ostream&)>& write);
  /// Throws InputError naming the file when it is missing or not JSON.
  static nlohmann::json read_json(const std::filesystem::path& path);

  /// Held while a result file is being written: a process that abandons running work (see the
  /// CLI's stop handling) takes it first, so it never exits halfway through a write.
  static std::mutex& write_mutex();

  /// Leftovers of a killed process (temporary siblings "*.partial-*").
  void remove_partials() const;

 private:
  std::filesystem::path dir_;
  std::shared_ptr<FinishedRuns> finished_;
};

}  // namespace uavtrack::engine
