#pragma once
// What the sweep tests share: a test suite's scratch folder, quiet sweep options into it, and a
// result folder's deterministic files (sweep.json, recordings/, runs/) to compare byte for byte.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>

#include "uavtrack/engine/runner.hpp"

namespace uavtrack::testing_support {

/// A fresh ::testing::TempDir()/<prefix><pid>, for SetUpTestSuite (delete it in TearDownTestSuite
/// after removing the folder).
inline std::filesystem::path* new_suite_root(const std::string& prefix) {
  auto* root = new std::filesystem::path(std::filesystem::path(::testing::TempDir()) /
                                         (prefix + std::to_string(::getpid())));
  std::filesystem::remove_all(*root);
  std::filesystem::create_directories(*root);
  return root;
}

inline engine::SweepOptions quiet_sweep_options(const std::filesystem::path& out_dir,
                                                int threads) {
  engine::SweepOptions o;
  o.out_dir = out_dir;
  o.threads = threads;
  o.progress = engine::ProgressMode::quiet;
  o.timing = false;
  return o;
}

/// Every deterministic file of a result folder (everything but timing/): path -> bytes.
inline std::map<std::string, std::string> result_files(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(entry.path(), dir).string();
    if (rel.rfind("timing", 0) == 0) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    files[rel] = bytes.str();
  }
  return files;
}

}  // namespace uavtrack::testing_support
