// `uavtrack import mocap CSV -o OUT.tum`: motion-capture CSV to a TUM trajectory.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/mocap.hpp"

namespace uavtrack::cli {
namespace {

struct MocapCommand {
  std::string input, output;
  MocapOptions options;
};

int run(const MocapCommand& c) {
  const MocapOptions& o = c.options;
  if (!(o.near_duplicate_s >= 0) || !(o.gap_s > 0) || !(o.glitch_speed_mps > 0))
    throw UsageError("import mocap: --near-duplicate must be >= 0, --gap and --glitch-speed > 0");
  MocapReport report;
  const Trajectory trajectory = read_mocap_csv(c.input, o, &report);
  write_tum(c.output, trajectory);
  std::cout << c.input << ": " << report.summary() << "; wrote " << c.output << "\n";
  return 0;
}

CommandRegistration register_import_mocap{
    "import-mocap", [](CLI::App& app) {
      CLI::App* group = cli::group(app, "import", "Import real data");
      auto* sub = group->add_subcommand(
          "mocap", "A motion-capture CSV (secs, nsecs, x, y, z columns) to a TUM trajectory");
      auto c = std::make_shared<MocapCommand>();
      sub->add_option("CSV", c->input, "The CSV file")->required();
      sub->add_option("-o,--output", c->output, "TUM trajectory to write")
          ->required()
          ->check(file_to_write());
      sub->add_option("--near-duplicate", c->options.near_duplicate_s,
                      "Drop rows closer than this to the previous kept row, s")
          ->capture_default_str();
      sub->add_option("--gap", c->options.gap_s, "Report spacing above this as a gap, s")
          ->capture_default_str();
      sub->add_option("--glitch-speed", c->options.glitch_speed_mps,
                      "A single sample implying a faster jump out and back is a glitch, m/s")
          ->capture_default_str();
      on_run(sub, [c] { return run(*c); });
    }};

}  // namespace
}  // namespace uavtrack::cli
