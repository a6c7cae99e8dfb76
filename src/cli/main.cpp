#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <iostream>
#include <system_error>
#include <vector>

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

// Levenshtein distance: how far a mistyped word is from a command's name.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// CLI11 takes an unknown word where a command is expected for an extra argument ("A subcommand
// is required") and `nosuch --help` for the main help (exit 0): every such word must name a
// command, else the error names it and the nearest command. Returns the exit code, 0 when fine.
int check_command_words(const CLI::App& app, int argc, char** argv) {
  const CLI::App* at = &app;
  std::string where;
  for (int i = 1; i < argc && !at->get_subcommands({}).empty(); ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return 0;  // options: CLI11's to check
    const CLI::App* next = nullptr;
    std::string nearest, names;
    std::size_t best = SIZE_MAX;
    for (const CLI::App* sub : at->get_subcommands({})) {
      if (sub->check_name(word)) next = sub;
      names += (names.empty() ? "" : ", ") + sub->get_name();
      if (const std::size_t d = edit_distance(word, sub->get_name()); d < best)
        best = d, nearest = sub->get_name();
    }
    if (!next) {
      const bool close = best <= std::max<std::size_t>(2, word.size() / 3);
      std::cerr << "uavtrack: " << where << word << ": unknown command; "
                << (close ? "did you mean " + nearest + "?" : "the commands are " + names)
                << " (see uavtrack " << where << "--help)\n";
      return 2;
    }
    where += word + " ";
    at = next;
  }
  return 0;
}

// Errors the machine, not the input, is to blame for: exit code 3 (README, --help).
bool is_environment(const std::error_code& code) {
  if (code.category() != std::generic_category() && code.category() != std::system_category())
    return false;
  switch (code.value()) {
    case ENOSPC:
    case EDQUOT:
    case EFBIG:
    case EACCES:
    case EPERM:
    case EROFS:
    case EIO:
    case EMFILE:
    case ENFILE:
      return true;
    default:
      return false;
  }
}

}  // namespace
}  // namespace uavtrack::cli

int main(int argc, char** argv) {
  using namespace uavtrack;
  CLI::App app{"uavtrack: benchmarking LiDAR-based UAV tracking with multi-scan integration"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "uavtrack 0.1");
  app.footer(
      "Exit codes: 0 done; 2 bad input or usage (one line: uavtrack: <file>: <where>: <what>); "
      "3 the environment failed (disk full, quota, permission denied, read-only filesystem: the "
      "OS error is named); 130 a sweep interrupted; 1 anything else (a bug: please report it).");

  auto& registered = cli::commands();
  std::sort(registered.begin(), registered.end(),
            [](const cli::Command& a, const cli::Command& b) { return a.name < b.name; });
  for (const auto& command : registered) command.setup(app);

  if (const int code = cli::check_command_words(app, argc, argv)) return code;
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
  } catch (const std::system_error& e) {  // std::filesystem::filesystem_error too
    const bool environment = cli::is_environment(e.code());
    std::cerr << "uavtrack: " << (environment ? "" : "error: ") << e.what() << "\n";
    return environment ? 3 : 1;
  } catch (const std::exception& e) {
    std::cerr << "uavtrack: error: " << e.what() << "\n";
    return 1;
  }
}
