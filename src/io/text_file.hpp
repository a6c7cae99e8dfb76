#pragma once
// Whole-file text reading and line iteration shared by the text readers (TUM, mocap CSV, JSON).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "uavtrack/io/json_reader.hpp"  // read_text

namespace uavtrack {

/// Calls f(line, line_number) for each line (1-based), without the '\n' and a trailing '\r'.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(line, ++line_no);
  }
}

}  // namespace uavtrack
