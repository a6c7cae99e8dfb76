#pragma once
// Subcommands register themselves: each lives in its own cmd_<name>.cpp with a static
// CommandRegistration, so adding one touches no other file. Example:
//
//   static CommandRegistration reg{"info", [](CLI::App& app) {
//     auto* sub = app.add_subcommand("info", "Summarise a recording");
//     auto opts = std::make_shared<InfoOptions>();
//     sub->add_option("REC", opts->path)->required();
//     on_run(sub, [opts] { return run_info(*opts); });
//   }};
//
// Nested commands share a parent through group(app, "import", "...").
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "uavtrack/core/error.hpp"

namespace uavtrack::cli {

/// Returns the process exit code; InputError / UsageError escape to main (exit 2).
using Action = std::function<int()>;
using Setup = std::function<void(CLI::App& app)>;

struct Command {
  std::string name;  // registration order does not matter: commands are set up sorted by name
  Setup setup;
};

std::vector<Command>& commands();

struct CommandRegistration {
  CommandRegistration(std::string name, Setup setup) {
    commands().push_back({std::move(name), std::move(setup)});
  }
};

/// Runs `action` after parsing when `sub` was chosen.
void on_run(CLI::App* sub, Action action);

/// The subcommand `name` of `app`, created (requiring one subcommand of its own) if missing.
CLI::App* group(CLI::App& app, const std::string& name, const std::string& description);

/// Checks an option naming a file to write: "t/" or an existing directory is a usage error
/// saying a file is expected (a directory output takes "out" and "out/" alike).
inline const CLI::Validator& file_to_write() {
  static const CLI::Validator validator(
      [](const std::string& value) -> std::string {
        if (!value.empty() && (value.back() == '/' || std::filesystem::is_directory(value)))
          return value + " is a directory: a file is expected";
        return {};
      },
      "FILE");
  return validator;
}

/// A command's flags by the library setting (SettingError::field) each one sets.
using FlagOfField = std::map<std::string, std::string>;

/// Runs `call`; a SettingError about a field one of `flags` sets comes out naming that flag.
template <typename Call>
auto naming_flags(const FlagOfField& flags, Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const SettingError& e) {
    const auto flag = flags.find(e.field());
    if (flag == flags.end()) throw;
    throw UsageError(flag->second + ": " + e.problem());
  }
}

}  // namespace uavtrack::cli
