// What the campaign and tuning tests share: paths into the source tree and a temporary folder
// per test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace auvsim::campaign::testing {

inline std::string source_path(const std::string& relative) {
  return (std::filesystem::path(AUVSIM_SOURCE_DIR) / relative).string();
}

/// A fresh temporary folder named after the running test, removed at its end.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           ("auvsim-" + std::string(test->test_suite_name()) + "-" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" + test->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace auvsim::campaign::testing
