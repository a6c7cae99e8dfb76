#pragma once
// Where and when results were produced: the machine, commit, UTC date. One place gathers the
// machine's facts; each file format names them its own way (sweep-info.json, the perf history).
#include <nlohmann/json.hpp>
#include <string>

namespace uavtrack::engine {

struct Machine {
  std::string cpu;       // /proc/cpuinfo "model name", "unknown" elsewhere
  unsigned cpus = 0;     // hardware threads
  std::string compiler;  // of this build
  std::string host;      // uname; empty when unknown
  std::string kernel;    // "<sysname> <release>"
};
Machine this_machine();

std::string cpu_model();        // /proc/cpuinfo "model name", "unknown" elsewhere
std::string git_commit();       // `git rev-parse --short HEAD` in the working directory, or ""
std::string utc_now();          // ISO 8601, seconds
nlohmann::json machine_info();  // sweep-info.json: {nproc, cpu, commit, date}

}  // namespace uavtrack::engine
