#include "uavtrack/engine/machine.hpp"

#include <sys/utsname.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <thread>

namespace uavtrack::engine {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

std::string git_commit() {
  const std::unique_ptr<FILE, int (*)(FILE*)> pipe(
      ::popen("git rev-parse --short HEAD 2>/dev/null", "r"), ::pclose);
  if (!pipe) return "";
  char buffer[64] = {};
  if (!std::fgets(buffer, sizeof buffer, pipe.get())) return "";
  std::string commit(buffer);
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

namespace {

// Clang defines __GNUC__ too (as 4.2.1), so it is asked first.
std::string compiler() {
#if defined(__clang__)
  std::string version = __clang_version__;  // "14.0.6 ": a trailing space
  while (!version.empty() && version.back() == ' ') version.pop_back();
  return "Clang " + version;
#elif defined(__GNUC__)
  return "GCC " __VERSION__;
#else
  return "unknown compiler";
#endif
}

}  // namespace

Machine this_machine() {
  Machine m{cpu_model(), std::thread::hardware_concurrency(), compiler(), "", ""};
  utsname u{};
  if (uname(&u) == 0) {
    m.host = u.nodename;
    m.kernel = std::string(u.sysname) + " " + u.release;
  }
  return m;
}

nlohmann::json machine_info() {
  const Machine machine = this_machine();
  return {
      {"nproc", machine.cpus}, {"cpu", machine.cpu}, {"commit", git_commit()}, {"date", utc_now()}};
}

}  // namespace uavtrack::engine
