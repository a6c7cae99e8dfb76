#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

namespace {
Action& chosen() {
  static Action action;
  return action;
}
}  // namespace

void on_run(CLI::App* sub, Action action) {
  sub->callback([action = std::move(action)] { chosen() = action; });
}

CLI::App* group(CLI::App& app, const std::string& name, const std::string& description) {
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == name) return sub;
  CLI::App* sub = app.add_subcommand(name, description);
  sub->require_subcommand(1);
  return sub;
}

namespace {

// "sweep", "sim pattern": the subcommands parsed so far, so the error says where it is.
std::string parsed_command(const CLI::App& app) {
  std::string path;
  for (const CLI::App* at = &app; !at->get_subcommands().empty();) {
    at = at->get_subcommands().front();
    path += (path.empty() ? "" : " ") + at->get_name();
  }
  return path;
}

// Help and --version print as CLI11 formats them; a wrong option is one line like every other
// error, so scripts can grep a single format.
int parse_error(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
  std::string what = e.what();
  std::replace(what.begin(), what.end(), '\n', ' ');
  while (!what.empty() && what.back() == ' ') what.pop_back();
  const std::string where = parsed_command(app);
  std::cerr << "uavtrack: " << (where.empty() ? "" : where + ": ") << what << " (see uavtrack "
            << (where.empty() ? "" : where + " ") << "--help)\n";
  return 2;
}

}  // namespace
}  // namespace uavtrack::cli

int main(int argc, char** argv) {
  using namespace uavtrack;
  CLI::App app{"uavtrack: benchmarking LiDAR-based UAV tracking with multi-scan integration"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "uavtrack 0.1");

  auto& registered = cli::commands();
  std::sort(registered.begin(), registered.end(),
            [](const cli::Command& a, const cli::Command& b) { return a.name < b.name; });
  for (const auto& command : registered) command.setup(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli::parse_error(app, e);
  }
  try {
    return cli::chosen() ? cli::chosen()() : 2;
  } catch (const InputError& e) {
    std::cerr << "uavtrack: " << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "uavtrack: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "uavtrack: error: " << e.what() << "\n";
    return 1;
  }
}
