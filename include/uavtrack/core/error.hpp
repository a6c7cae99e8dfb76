#pragma once
// The errors of every layer (header-only, below io), so the CLI reports all bad input the same
// way: "<file>: <where>: <what>" on one line, exit code 2.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace uavtrack {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& where, const std::string& what)
      : std::runtime_error(file.string() + ": " + where + ": " + what),
        file_(file),
        where_(where),
        what_(what) {}

  const std::filesystem::path& file() const noexcept { return file_; }
  const std::string& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return what_; }

 private:
  std::filesystem::path file_;
  std::string where_;
  std::string what_;
};

/// A wrong option or argument (unknown filter, N = 0, ...): also exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A setting out of range, named by its field (`scan_period_s`, `radii`): the same setting comes
/// from a JSON file or from a command-line flag, and only the caller knows which to name.
class SettingError : public UsageError {
 public:
  SettingError(const std::string& field, const std::string& problem)
      : UsageError(field + ": " + problem), field_(field), problem_(problem) {}

  const std::string& field() const noexcept { return field_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string field_;
  std::string problem_;
};

inline std::string at_byte(std::uint64_t offset) {
  return "byte " + std::to_string(offset);
}
inline std::string at_line(std::uint64_t line) {
  return "line " + std::to_string(line);
}

}  // namespace uavtrack
