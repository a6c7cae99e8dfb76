// The test executables' main: gtest's, and `--uavtrack_list_layers=FILE`, which writes the layer
// of every test (the folder of its source under tests/), one a line in the order of gtest's
// listing, for ctest's labels (`ctest -L track`; CMakeLists.txt reads the file).
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

namespace {

std::string layer_of(std::string_view file) {
  const std::string_view marker = "/tests/";
  const auto at = file.rfind(marker);
  if (at == std::string_view::npos) return "unknown";
  const std::string_view rest = file.substr(at + marker.size());
  return std::string(rest.substr(0, rest.find('/')));
}

int list_layers(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  const auto& tests = *::testing::UnitTest::GetInstance();
  for (int s = 0; s < tests.total_test_suite_count(); ++s) {
    const auto& suite = *tests.GetTestSuite(s);
    for (int t = 0; t < suite.total_test_count(); ++t)
      out << layer_of(suite.GetTestInfo(t)->file()) << '\n';
  }
  out.close();
  if (out) return 0;
  std::cerr << path << ": cannot write the tests' layers\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const std::string_view flag = "--uavtrack_list_layers=";
  if (argc == 2 && std::string_view(argv[1]).starts_with(flag))
    return list_layers(std::string(argv[1] + flag.size()));
  return RUN_ALL_TESTS();
}
