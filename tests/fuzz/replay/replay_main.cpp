// Replays a fuzz target's kept corpus (tests/fuzz/corpus/<target>/) through its harness in the
// normal test build, so every input that once crashed a parser stays a regression test without
// clang or libFuzzer. Every harness is linked into this one binary (fuzz_support.hpp,
// UAVTRACK_FUZZ_TARGET). A crash aborts (the test fails); an unknown target or an empty corpus
// fails too, so a wrong name or path cannot pass silently.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../fuzz_support.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s TARGET CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const uavtrack::fuzz::Target harness = uavtrack::fuzz::find_target(argv[0], argv[1]);
  if (harness == nullptr) return 2;
  std::vector<fs::path> inputs;
  for (const auto& entry : fs::recursive_directory_iterator(argv[2]))
    if (entry.is_regular_file()) inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::fprintf(stderr, "%s: no corpus inputs\n", argv[2]);
    return 1;
  }
  for (const fs::path& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    std::fprintf(stderr, "%s\n", input.c_str());  // the last line names a crashing input
    harness(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%s: %zu inputs replayed\n", argv[1], inputs.size());
  return 0;
}
