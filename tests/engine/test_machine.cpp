// The machine's facts are gathered once; each file format keeps its own keys.
#include <gtest/gtest.h>

#include "uavtrack/engine/machine.hpp"

namespace uavtrack::engine {
namespace {

TEST(Machine, SweepInfoKeysComeFromTheOneDescription) {
  const Machine machine = this_machine();
  EXPECT_GT(machine.cpus, 0u);
  EXPECT_FALSE(machine.cpu.empty());
  // The compiler that built this test built the library too (one tree, one compiler).
#if defined(__clang__)
  const std::string compiler = "Clang " + std::to_string(__clang_major__) + ".";
#else
  const std::string compiler = "GCC " + std::to_string(__GNUC__) + ".";
#endif
  EXPECT_EQ(machine.compiler.rfind(compiler, 0), 0u) << machine.compiler;
  const nlohmann::json info = machine_info();
  EXPECT_EQ(info.size(), 4u);
  EXPECT_EQ(info.at("nproc"), machine.cpus);
  EXPECT_EQ(info.at("cpu"), machine.cpu);
  EXPECT_TRUE(info.contains("commit"));
  EXPECT_EQ(info.at("date").get<std::string>().size(), 20u);  // 2026-01-01T00:00:00Z
}

}  // namespace
}  // namespace uavtrack::engine
