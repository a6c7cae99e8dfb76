// The machine's facts are gathered once; each file format keeps its own keys.
#include <gtest/gtest.h>

#include "uavtrack/engine/machine.hpp"

namespace uavtrack::engine {
namespace {

TEST(Machine, SweepInfoKeysComeFromTheOneDescription) {
  const Machine machine = this_machine();
  EXPECT_GT(machine.cpus, 0u);
  EXPECT_FALSE(machine.cpu.empty());
  EXPECT_EQ(machine.compiler.rfind("GCC ", 0), 0u);
  const nlohmann::json info = machine_info();
  EXPECT_EQ(info.size(), 4u);
  EXPECT_EQ(info.at("nproc"), machine.cpus);
  EXPECT_EQ(info.at("cpu"), machine.cpu);
  EXPECT_TRUE(info.contains("commit"));
  EXPECT_EQ(info.at("date").get<std::string>().size(), 20u);  // 2026-01-01T00:00:00Z
}

}  // namespace
}  // namespace uavtrack::engine
