// A real `uavtrack sweep` process interrupted by SIGINT, SIGTERM or SIGKILL at several points,
// then resumed with the same command, ends with the same result files, byte for byte, as a run
// that was never interrupted. Each interruption is certain: the sweep stops itself once its
// N-th run file is on disk (the hidden --stop-self-after), and the signal arrives then.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "engine/synthetic_recording.hpp"

extern char** environ;

namespace uavtrack {
namespace {
namespace fs = std::filesystem;

// One folder per process: the machine's /tmp is shared, and another checkout's ctest may run
// this test at the same time.
fs::path signals_scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("uavtrack_cli_signals-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> sweep_args(const fs::path& rec, const fs::path& out,
                                    std::size_t stop_self_after = 0) {
  std::vector<std::string> args{UAVTRACK_CLI_PATH,
                                "sweep",
                                rec.string(),
                                "--filters",
                                "kf,ekf,cv",
                                "--scans",
                                "1,2,3,4",
                                "--modes",
                                "tumbling,sliding",
                                "--radii",
                                "0.3,0.5",
                                "--threads",
                                "1",
                                "--no-timing",
                                "-q",
                                "-o",
                                out.string()};
  if (stop_self_after > 0)
    args.insert(args.end(), {"--stop-self-after", std::to_string(stop_self_after)});
  return args;
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, 0), pid);
  return status;
}

std::size_t finished_runs(const fs::path& out) {
  std::error_code ec;
  std::size_t n = 0;
  for (fs::directory_iterator it(out / "runs", ec), end; !ec && it != end; it.increment(ec))
    n += it->path().extension() == ".json";
  return n;
}

// sweep.json, recordings/ and runs/: path -> bytes (timing/ is a measurement).
std::map<std::string, std::string> result_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(entry.path(), dir).string();
    if (!entry.is_regular_file() || rel.rfind("timing", 0) == 0) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files[rel] = {std::istreambuf_iterator<char>(in), {}};
  }
  return files;
}

TEST(CliSweepSignals, InterruptedAndResumedEqualsUninterrupted) {
  const fs::path dir = signals_scratch("sweep");
  testing_support::write_synthetic_recording(dir / "rec", 3.0);
  ASSERT_EQ(WEXITSTATUS(wait_for(spawn(sweep_args(dir / "rec", dir / "whole")))), 0);
  const auto whole = result_files(dir / "whole");
  const std::size_t total = finished_runs(dir / "whole");
  ASSERT_EQ(total, 3u * 4 * 2 * 2);

  // SIGINT and SIGTERM stop gracefully (exit 130; the group running may finish first),
  // SIGKILL at once; early and halfway.
  const std::pair<int, std::size_t> cuts[] = {
      {SIGINT, 1}, {SIGTERM, total / 2}, {SIGKILL, 1}, {SIGKILL, total / 2}};
  for (const auto& [signal, after] : cuts) {
    SCOPED_TRACE(std::string(strsignal(signal)) + " after " + std::to_string(after) + " runs");
    const fs::path out = dir / ("cut_" + std::to_string(signal) + "_" + std::to_string(after));
    const pid_t pid = spawn(sweep_args(dir / "rec", out, after));
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, WUNTRACED), pid);
    ASSERT_TRUE(WIFSTOPPED(status)) << "the sweep ended before its " << after << "-th run";
    EXPECT_EQ(finished_runs(out), after);
    kill(pid, signal);
    kill(pid, SIGCONT);
    status = wait_for(pid);
    if (signal == SIGKILL) {
      EXPECT_TRUE(WIFSIGNALED(status));
      EXPECT_EQ(finished_runs(out), after);
    } else {
      EXPECT_EQ(WEXITSTATUS(status), 130);
      EXPECT_LT(finished_runs(out), total);
    }
    ASSERT_EQ(WEXITSTATUS(wait_for(spawn(sweep_args(dir / "rec", out)))), 0);
    EXPECT_EQ(result_files(out), whole);
  }
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace uavtrack
