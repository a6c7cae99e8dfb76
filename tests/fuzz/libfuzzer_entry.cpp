// The libFuzzer entry points of the one fuzzer binary: the environment variable
// UAVTRACK_FUZZ_TARGET names the harness to fuzz (scripts/fuzz sets it per target).
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.hpp"

namespace {
uavtrack::fuzz::Target chosen_harness = nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** argv) {
  const char* name = std::getenv("UAVTRACK_FUZZ_TARGET");
  if (name == nullptr) {
    std::fprintf(stderr, "%s: set UAVTRACK_FUZZ_TARGET to the harness to fuzz\n", (*argv)[0]);
    std::exit(2);
  }
  chosen_harness = uavtrack::fuzz::find_target((*argv)[0], name);
  if (chosen_harness == nullptr) std::exit(2);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return chosen_harness(data, size);
}
