// Helpers for tests that write altered copies of the shipped files (internal to the tests).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace auvsim::test {

namespace fs = std::filesystem;

/// {key, value} pairs for edit_lines.
using Edits = std::vector<std::pair<std::string, std::string>>;

/// The whole file as text ("" if it cannot be read).
inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// 1-based number of the first line of `text` that contains `needle`, 0 if none.
inline int line_containing(const std::string& text, const std::string& needle) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find(needle) != std::string::npos) return number;
  }
  return 0;
}

/// `text` with, for each {key, value}, the first line that sets `key` replaced by
/// "key = value"; an empty value removes the line.
inline std::string edit_lines(const std::string& text, const Edits& edits) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (const auto& [key, value] : edits) {
    bool found = false;
    for (std::string& line : lines) {
      const std::size_t start = line.find_first_not_of(' ');
      if (start == std::string::npos || line.compare(start, key.size(), key) != 0) continue;
      const std::size_t equals = line.find_first_not_of(' ', start + key.size());
      if (equals == std::string::npos || line[equals] != '=') continue;
      line = value.empty() ? std::string() : key + " = " + value;
      found = true;
      break;
    }
    EXPECT_TRUE(found) << "no line sets '" << key << "'";
  }
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

}  // namespace auvsim::test
