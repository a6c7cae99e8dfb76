// `uavtrack ape` prints what `evo_ape tum REF EST [-a] [-s] --t_max_diff X` prints, for every
// case of tests/data/evo-reference. The reference holds evo's numbers (expected.json), not
// its console text, so the text is rebuilt as evo builds it: the title of main_ape.py, then
// Result.pretty_str() ("{:>10}\t{:.6f}" per statistic, sorted by name).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace uavtrack {
namespace {
namespace fs = std::filesystem;

fs::path ape_reference_dir() {
  return fs::path(UAVTRACK_SOURCE_DIR) / "tests" / "data" / "evo-reference";
}

std::string evo_printout(const nlohmann::json& expected, bool align, bool correct_scale) {
  std::string text = "APE w.r.t. translation part (m)\n";
  if (align)
    text +=
        correct_scale ? "(with Sim(3) Umeyama alignment)\n" : "(with SE(3) Umeyama alignment)\n";
  else
    text += correct_scale ? "(scale corrected)\n" : "(not aligned)\n";
  text += "\n";
  for (const char* name : {"max", "mean", "median", "min", "rmse", "sse", "std"}) {
    char line[64];
    std::snprintf(line, sizeof line, "%10s\t%.6f\n", name, expected.at(name).get<double>());
    text += line;
  }
  return text;
}

std::string ape_printout(const fs::path& dir, const std::string& options) {
  const fs::path out =
      fs::path(::testing::TempDir()) / ("uavtrack_cli_ape_" + dir.filename().string());
  const std::string command = std::string("'") + UAVTRACK_CLI_PATH + "' ape '" +
                              (dir / "ref.tum").string() + "' '" + (dir / "est.tum").string() +
                              "' " + options + " >'" + out.string() + "'";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  std::ifstream in(out, std::ios::binary);
  std::string text{std::istreambuf_iterator<char>(in), {}};
  fs::remove(out);
  return text;
}

TEST(CliApe, PrintsEveryEvoReferenceCaseAsEvoDoes) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(ape_reference_dir())) {
    if (!fs::exists(entry.path() / "expected.json")) continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path() / "expected.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    const bool align = j.at("options").at("align"), scale = j.at("options").at("correct_scale");
    char max_diff[64];
    std::snprintf(max_diff, sizeof max_diff, "%.17g",
                  j.at("options").at("t_max_diff").get<double>());
    const std::string options =
        std::string(align ? "-a " : "") + (scale ? "-s " : "") + "--t-max-diff " + max_diff;
    EXPECT_EQ(ape_printout(entry.path(), options), evo_printout(j.at("expected"), align, scale));
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

}  // namespace
}  // namespace uavtrack
