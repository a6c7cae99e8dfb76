// The test executables' main: gtest's, and `--uavtrack_list_layers=FILE`, which writes each test's
// ctest name and layer (the folder of its source under tests/), "NAME LAYER" a line, for ctest's
// labels (`ctest -L track`): tests/labels.cmake looks each discovered test up by name.
#include <gtest/gtest.h>

#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "uavtrack/io/atomic_file.hpp"

namespace {

// The folder under tests/ of a source file, or "" for a file in none.
std::string layer_of(std::string_view file) {
  const std::string_view marker = "/tests/";
  const auto at = file.rfind(marker);
  if (at == std::string_view::npos) return {};
  const std::string_view rest = file.substr(at + marker.size());
  const auto slash = rest.find('/');
  return slash == std::string_view::npos ? std::string() : std::string(rest.substr(0, slash));
}

// The name gtest_discover_tests (NO_PRETTY_VALUES, no TEST_PREFIX) gives the test, made by CMake's
// GoogleTestAddTests.cmake from the --gtest_list_tests lines: "Suite.Test", e.g.
// "Inst/Suite.Test/param". (Typed and DISABLED_ tests, which the project has none of, are named
// otherwise there; tests/labels.cmake would stop ctest naming such a test.)
std::string ctest_name(const ::testing::TestSuite& suite, const ::testing::TestInfo& test) {
  return std::string(suite.name()) + '.' + test.name();
}

int list_layers(const std::string& path) {
  std::string lines;
  const auto& tests = *::testing::UnitTest::GetInstance();
  for (int s = 0; s < tests.total_test_suite_count(); ++s) {
    const auto& suite = *tests.GetTestSuite(s);
    for (int t = 0; t < suite.total_test_count(); ++t) {
      const auto& test = *suite.GetTestInfo(t);
      const std::string layer = layer_of(test.file());
      if (layer.empty()) {
        std::cerr << test.file() << ": " << ctest_name(suite, test)
                  << ": not in a layer's folder tests/<layer>/: no ctest label\n";
        return 1;
      }
      lines += ctest_name(suite, test) + ' ' + layer + '\n';
    }
  }
  try {
    uavtrack::write_text_atomically(path, lines);
  } catch (const std::exception& e) {
    std::cerr << path << ": cannot write the tests' layers: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const std::string_view flag = "--uavtrack_list_layers=";
  if (argc == 2 && std::string_view(argv[1]).starts_with(flag))
    return list_layers(std::string(argv[1] + flag.size()));
  return RUN_ALL_TESTS();
}
