// The test executables' main: gtest's, and `--uavtrack_list_layers=FILE`, which writes each test's
// ctest name and layer (the folder of its source under tests/), "NAME LAYER" a line, for ctest's
// labels (`ctest -L track`): CMakeLists.txt's labels script looks each discovered test up by name.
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

std::string_view without_disabled(std::string_view name) {
  const std::string_view disabled = "DISABLED_";
  return name.starts_with(disabled) ? name.substr(disabled.size()) : name;
}

// A type parameter as --gtest_list_tests prints it (gtest's PrintOnOneLine): newlines escaped,
// cut after 250 characters.
std::string on_one_line(std::string_view text) {
  std::string line;
  for (const char c : text) {
    if (line.size() >= 250) return line + "...";
    line += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return line;
}

// The name gtest_discover_tests (NO_PRETTY_VALUES, no TEST_PREFIX) gives the test: CMake's
// GoogleTestAddTests.cmake makes it from the --gtest_list_tests lines. It is "Suite.Test" (e.g.
// "Inst/Suite.Test/param"), less a leading DISABLED_ of each; of a typed suite ("Suite/0",
// "Inst/Suite/0") it keeps the text before the first '/' and appends the type: "Suite.Test<int>".
std::string ctest_name(const ::testing::TestSuite& suite, const ::testing::TestInfo& test) {
  std::string_view suite_name = suite.name();
  const char* const type = suite.type_param();
  if (type != nullptr) suite_name = suite_name.substr(0, suite_name.find('/'));
  std::string name(without_disabled(suite_name));
  name += '.';
  name += without_disabled(test.name());
  if (type != nullptr) name += '<' + on_one_line(type) + '>';
  return name;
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
