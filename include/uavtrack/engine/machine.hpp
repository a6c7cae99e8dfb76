#pragma once
// Where and when results were produced: nproc, CPU model, commit, UTC date.
#include <nlohmann/json.hpp>
#include <string>

namespace uavtrack::engine {

std::string cpu_model();        // /proc/cpuinfo "model name", "unknown" elsewhere
std::string git_commit();       // `git rev-parse --short HEAD` in the working directory, or ""
std::string utc_now();          // ISO 8601, seconds
nlohmann::json machine_info();  // {nproc, cpu, commit, date}

}  // namespace uavtrack::engine
