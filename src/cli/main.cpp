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
    return app.exit(e) == 0 ? 0 : 2;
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
